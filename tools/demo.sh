#!/usr/bin/env bash
# tools/demo.sh -- set up, build, and render every scene under scenes/ into out/ (EXR + PNG).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/setup.sh"
mkdir -p "$root/out"
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  echo "demo: $name" >&2
  "$root/build/glint" render "$scene" -o "$root/out/$name.exr" --png "$root/out/$name.png"
done
echo "demo: images in out/" >&2
