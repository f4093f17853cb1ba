#!/usr/bin/env bash
# tests/install/consumer.sh BUILD SOURCE SCRATCH -- `cmake --install` of BUILD into a scratch
# prefix, then a project of its own (tests/install/consumer/) finds it with
# find_package(glint CONFIG REQUIRED), builds against glint::render, glint::diff and
# glint::golden and runs; a version the tree is not (9.9) is refused by glintConfigVersion;
# a program built with `pkg-config --cflags --libs glint` alone runs; the installed glint
# runs. Exit 0 when all of it holds.
set -euo pipefail
build=$1 src=$2 scratch=$3
fail() { echo "consumer.sh: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"
for f in bin/glint lib/cmake/glint/glintConfig.cmake lib/cmake/glint/glintConfigVersion.cmake \
         lib/cmake/glint/glintTargets.cmake lib/pkgconfig/glint.pc lib/libglint_diff.a \
         lib/libglint_golden.a lib/libglint_render.a include/glint/diff/flip.h \
         include/glint/golden/port_check.h include/glint/render/render_frame.h; do
  [ -e "$prefix/$f" ] || fail "the install lacks $f"
done
"$prefix/bin/glint" --version | grep -qE '^glint [0-9]+\.[0-9]+' || fail "installed glint --version"

cmake -S "$src/tests/install/consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$scratch/configure.log" 2>&1 ||
  { cat "$scratch/configure.log" >&2; fail "find_package(glint) failed"; }
grep -q "glint 0.1" "$scratch/configure.log" || fail "the consumer did not see glint's version"
cmake --build "$scratch/consumer" >"$scratch/build.log" 2>&1 ||
  { tail -30 "$scratch/build.log" >&2; fail "the consumer did not build"; }
out=$("$scratch/consumer/consumer" "$src/tests/data/tiny.json")
echo "$out"
grep -q ": ok$" <<<"$out" || fail "the consumer's run disagrees"

if cmake -S "$src/tests/install/consumer" -B "$scratch/too-new" -G Ninja \
     -DCMAKE_PREFIX_PATH="$prefix" -DGLINT_REQUIRED_VERSION=9.9 >"$scratch/too-new.log" 2>&1; then
  fail "find_package(glint 9.9) accepted version 0.1"
fi
grep -q "with requested version \"9.9\"" "$scratch/too-new.log" || fail "no version message for 9.9"

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
[ "$(pkg-config --modversion glint)" = "0.1" ] || fail "pkg-config --modversion glint"
# shellcheck disable=SC2046
g++ -O1 -o "$scratch/pkg_config_consumer" "$src/tests/install/pkg_config_consumer.cpp" \
  $(pkg-config --cflags --libs glint) || fail "the pkg-config consumer did not build"
"$scratch/pkg_config_consumer" || fail "the pkg-config consumer's run"
echo "consumer.sh: the installed tree works from $prefix"
