#!/usr/bin/env bash
# tools/test.sh -- set up, build, and run the whole test suite through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/setup.sh"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)" "$@"
