#!/usr/bin/env bash
# studies/golden_study/golden_study.sh -- the measurements behind docs/porting.md's tolerances.
#
# Renders every scene in scenes/ with variants of glint and compares each render with its
# golden (golden/NAME/image.exr, made by the default -O2 GCC build) using `glint diff`,
# counting the pixels over a ladder of absolute thresholds. Variants:
#   reference     the default -O2 GCC build of the same copy (compared with golden/)
#   O0            the same sources built at -O0 (GCC, CMAKE_BUILD_TYPE=Debug, no -g)
#   clang         the same sources built by clang++ at -O2 (another compiler)
#   interp_ulp    barycentric b0 of every fragment raised by one float ulp (tile.cpp)
#   sampler_ulp   the bilinear texel coordinate raised by one ulp (sampler.cpp)
#   fill_rule     top-left rule inverted: ties go to bottom-right edges (tile.cpp)
#   pixel_centre  sample at the pixel's corner, not its centre (D3D9's half-pixel offset)
# Faults are made by patching a COPY of the source tree (sed), never the tree itself; the
# renderer has no fault hooks. Not part of the test run: it builds three extra trees (reference, -O0, clang)
# (minutes on two cores).
#
# usage: studies/golden_study/golden_study.sh [BUILD] [WORK]
#   BUILD  the default build with glint and the goldens' binary (default: build)
#   WORK   scratch folder for the copies and builds (default: /tmp/glint-study)
# Output: one table row per variant and scene on stdout (also WORK/study.tsv).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work=${2:-/tmp/glint-study}
glint=$build/glint
jobs=${JOBS:-2}
mkdir -p "$work"

# A copy of the source tree. Only files whose content changed are rewritten, with a fresh
# mtime: keeping the tree's mtimes would let ninja skip a source edited before its stale
# object was built.
copy_tree() {  # DEST
  local stage=$1.stage
  rm -rf "$stage" && mkdir -p "$stage" "$1"
  (cd "$root" && tar --exclude='./build*' --exclude='./.git' -cf - .) | tar -xf - -C "$stage"
  (cd "$stage" && find . -type f) | while read -r f; do
    cmp -s "$stage/$f" "$1/$f" || { mkdir -p "$(dirname "$1/$f")"; cp "$stage/$f" "$1/$f"; }
  done
  rm -rf "$stage"
}

build_tree() {  # SRC BUILD_DIR CMAKE_ARGS...
  local src=$1 dir=$2; shift 2
  cmake -S "$src" -B "$dir" -G Ninja "$@" >/dev/null
  nice ninja -C "$dir" -j"$jobs" glint >"$dir.log" 2>&1 || { tail -20 "$dir.log"; exit 1; }
}

thresholds=(0 1e-7 1e-6 1e-5 1e-4 1e-3 0.00392 0.1)  # 0.00392 = 1/255
printf 'variant\tscene\tmax_error\tmean_error' | tee "$work/study.tsv"
for t in "${thresholds[@]}"; do printf '\tpx>%s' "$t"; done | tee -a "$work/study.tsv"
printf '\n' | tee -a "$work/study.tsv"

# Every variant is compared with golden/. Run `glint golden update` with BUILD first, from
# the same sources, so that only the variant's change counts; the `reference` rows (the
# copy's own -O2 build) show that it is so: they must be all zero.
render_all() {  # VARIANT GLINT_BINARY
  mkdir -p "$work/renders/$1"
  for scene in "$root"/scenes/*.json; do
    "$2" render "$scene" -o "$work/renders/$1/$(basename "$scene" .json).exr" --threads "$jobs"
  done
}
measure() {  # VARIANT REFERENCE_DIR_OR_golden
  local variant=$1 ref=$2
  for scene in "$root"/scenes/*.json; do
    local name; name=$(basename "$scene" .json)
    local a=$work/renders/$ref/$name.exr b=$work/renders/$variant/$name.exr
    [ "$ref" = golden ] && a=$root/golden/$name/image.exr
    [ -f "$a" ] || { echo "no $a (glint golden update)" >&2; continue; }
    # Two diffs give eight counts: pixels over fail, hardfail, warn and hardwarn each.
    local r1 r2
    r1=$("$glint" diff "$a" "$b" --json --fail 0 --hardfail 1e-7 --warn 1e-6 --hardwarn 1e-5 || true)
    r2=$("$glint" diff "$a" "$b" --json --fail 1e-4 --hardfail 1e-3 --warn 0.00392 --hardwarn 0.1 || true)
    printf '%s\t%s\t%s\t%s' "$variant" "$name" "$(jq -r .max_error <<<"$r1")" \
      "$(jq -r .mean_error <<<"$r1")"
    for r in "$r1" "$r2"; do
      printf '\t%s' $(jq -r '.pixels_over | "\(.fail) \(.hardfail) \(.warn) \(.hardwarn)"' <<<"$r")
    done
    printf '\n'
  done | tee -a "$work/study.tsv"
}

copy_tree "$work/src"
build_tree "$work/src" "$work/build-reference" -DCMAKE_BUILD_TYPE=Release
render_all reference "$work/build-reference/glint"
measure reference golden

build_tree "$work/src" "$work/build-O0" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
render_all O0 "$work/build-O0/glint"
measure O0 golden

# Faults: the reference tree patched and rebuilt per fault (only the patched file
# recompiles), then restored from its own copy.
fault() {  # NAME FILE FROM TO
  local name=$1 file=$work/src/$2 from=$3 to=$4
  cp -p "$file" "$file.orig"
  grep -qF -- "$from" "$file" || { echo "fault $name: pattern not found in $2" >&2; return; }
  FROM=$from TO=$to perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/g' "$file"
  grep -q '<cmath>' "$file" || sed -i '1i #include <cmath>' "$file"  # for std::nextafter
  nice ninja -C "$work/build-reference" -j"$jobs" glint >/dev/null
  render_all "$name" "$work/build-reference/glint"
  measure "$name" golden
  mv "$file.orig" "$file"
  touch "$file"
}
fault interp_ulp src/raster/tile.cpp "b[0][i] = c.e[0][i] / area;" \
  "b[0][i] = std::nextafter(c.e[0][i] / area, 2.0f);"
fault sampler_ulp src/raster/sampler.cpp "const float x = sanitize(uv.x * w - 0.5f)" \
  "const float x = sanitize(std::nextafter(uv.x * w - 0.5f, 1e30f))"
fault fill_rule src/raster/tile.cpp "e.bias = top_left ? 0 : 1;" "e.bias = top_left ? 1 : 0;"
fault pixel_centre src/raster/tile.cpp "return int64_t(i) * kSubpixelScale + kSubpixelHalf;" \
  "return int64_t(i) * kSubpixelScale;"

nice ninja -C "$work/build-reference" -j"$jobs" glint >/dev/null  # the real sources again

if command -v clang++ >/dev/null && [ -z "${SKIP_CLANG:-}" ]; then
  build_tree "$work/src" "$work/build-clang" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++
  render_all clang "$work/build-clang/glint"
  measure clang golden
fi
