#!/usr/bin/env bash
# tools/test.sh -- set up, build, and run the whole test suite through ctest.
#   tools/test.sh [ctest args...]             the normal build in build/
#   tools/test.sh --preset NAME [ctest args...]
#                                             a CMakePresets.json preset: its folder, its
#                                             flags (.ci/run runs --preset ci: build-ci/,
#                                             warnings as errors), the same suite
#   tools/test.sh --sanitize [ctest args...]  ASan + UBSan (GLINT_SANITIZE=ON) in its own
#                                             folder build-sanitize/, without the large-page
#                                             operator new; any report fails its test
# Under --sanitize, tests labelled measures-memory are skipped, named on stderr: they compare
# the peak resident set with glint's own estimate, and ASan's shadow memory and quarantine
# are in that set without being the program's. Every other test runs.
# Every way: the tests run with TMPDIR the build folder's test-scratch/tmp, and files left
# there after ctest fail the run (run_ctest below).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

# ctest ARGS in the current folder (a build folder), with TMPDIR a fresh folder of its own
# that must be empty afterwards: a test or a tool it runs that leaves temporary files behind
# fails the suite, named (they would pile up in /tmp on every machine that runs it).
run_ctest() {
  local tmp status=0 left
  tmp="$PWD/test-scratch/tmp"
  rm -rf "$tmp" && mkdir -p "$tmp"
  TMPDIR=$tmp ctest "$@" || status=$?
  left=$(ls -A "$tmp")
  if [ -n "$left" ]; then
    echo "tools/test.sh: the tests left files in their temporary folder $tmp:" >&2
    sed 's/^/  /' <<<"$left" >&2
    [ $status -ne 0 ] || status=1
  fi
  return $status
}
if [ "${1:-}" = "--preset" ]; then
  [ -n "${2:-}" ] || { echo "tools/test.sh: --preset needs a name (CMakePresets.json)" >&2; exit 2; }
  preset=$2
  shift 2
  "$root/tools/setup.sh" --packages-only
  cd "$root"
  cmake --preset "$preset" >&2
  cmake --build --preset "$preset" >&2
  # The preset's folder, as CMakePresets.json names it (binaryDir, inherited), for ctest.
  build=$(python3 - "$root/CMakePresets.json" "$preset" <<'PY'
import json, sys
presets = {p["name"]: p for p in json.load(open(sys.argv[1]))["configurePresets"]}
p = presets[sys.argv[2]]
while "binaryDir" not in p:
    p = presets[p["inherits"]]
print(p["binaryDir"].replace("${sourceDir}", sys.argv[1].rsplit("/", 1)[0]))
PY
)
  # Configuring extracted the real meshes into the preset's folder, where the scenes'
  # $GLINT_MESH_DIR resolves (CMakeLists.txt); the CLI tests run there.
  cd "$build"
  run_ctest --output-on-failure -j "$(nproc)" "$@"
  exit
fi
"$root/tools/setup.sh"
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build="$root/build-sanitize"
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGLINT_SANITIZE=ON >&2
  fi
  cmake --build "$build" >&2
  # The scenes name ../build/meshes (made by setup.sh); the CLI tests run in the build folder.
  mkdir -p "$build/meshes"
  cp -n "$root"/build/meshes/*.off "$build/meshes/" 2>/dev/null || true
  cd "$build"
  # LeakSanitizer is off: it needs ptrace, which containers often refuse.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  skipped=$(ctest -N -L '^measures-memory$' | sed -n 's/^ *Test *#[0-9]*: //p')
  if [ -n "$skipped" ]; then
    echo "test.sh --sanitize: skipping $(wc -l <<<"$skipped") test(s) labelled measures-memory" \
      "(peak RSS against glint's estimate; ASan's shadow and quarantine are not glint's memory):" >&2
    sed 's/^/  /' <<<"$skipped" >&2
  fi
  # Not a skip: a sanitizer build has no large-page operator new, so its tests
  # (tests/core/large_pages_test.cpp) are not compiled in.
  echo "test.sh --sanitize: the large-page operator new and its tests are not in this build" >&2
  start=$(date +%s)
  status=0
  run_ctest --output-on-failure -j "$(nproc)" -LE '^measures-memory$' "$@" || status=$?
  echo "test.sh --sanitize: ctest took $(( $(date +%s) - start )) s" >&2
  exit $status
fi
cd "$root/build"
run_ctest --output-on-failure -j "$(nproc)" "$@"
