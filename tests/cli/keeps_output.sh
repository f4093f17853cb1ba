#!/usr/bin/env bash
# keeps_output.sh GLINT DATA_DIR SCRATCH: a failing render must leave an existing output as it was.
set -eu
glint=$1 data=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
"$glint" render "$data/tiny.json" -o "$dir/out.exr" --png "$dir/out.png"
sum_before=$(cat "$dir/out.exr" "$dir/out.png" | md5sum)
for bad in nan_mesh.json unknown_key.json missing_mesh.json; do
  if "$glint" render "$data/$bad" -o "$dir/out.exr" --png "$dir/out.png" 2>/dev/null; then
    echo "render of $bad succeeded" >&2; exit 1
  fi
done
# A failure at write time: the PNG's folder is a file, so the PNG cannot be written.
touch "$dir/blocker"
if "$glint" render "$data/tiny.json" -o "$dir/out.exr" --png "$dir/blocker/out.png" 2>/dev/null; then
  echo "render into an impossible path succeeded" >&2; exit 1
fi
[ "$(cat "$dir/out.exr" "$dir/out.png" | md5sum)" = "$sum_before" ] || { echo "output changed" >&2; exit 1; }
leftover=$(find "$dir" -name '*glint-tmp-*')
[ -z "$leftover" ] || { echo "temporary files left: $leftover" >&2; exit 1; }
echo ok
