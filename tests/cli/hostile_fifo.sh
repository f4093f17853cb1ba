#!/usr/bin/env bash
# hostile_fifo.sh GLINT DATA SCRATCH: a FIFO as scene, mesh, texture or diff input is refused
# at once (exit 2, or 4 for diff's file error) instead of waiting for a writer forever.
set -u
glint=$1 data=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
mkfifo "$dir/scene.json" "$dir/mesh.off" "$dir/texture.png" "$dir/image.exr"
echo '{"mesh": {"file": "mesh.off"}}' > "$dir/uses_mesh.json"
echo '{"mesh": {"procedural": "sphere"}, "highlights": {"texture": "texture.png"}}' > "$dir/uses_texture.json"
expect() {  # CODE REGEX ARGS...
  local code=$1 regex=$2; shift 2
  out=$(timeout 10 "$glint" "$@" 2>&1); rc=$?
  echo "$out"
  [ "$rc" -eq "$code" ] || { echo "glint $*: exit $rc, wanted $code" >&2; exit 1; }
  grep -qE -- "$regex" <<<"$out" || { echo "glint $*: output does not match /$regex/" >&2; exit 1; }
}
expect 2 "scene.json: not a regular file \(a FIFO\)" render "$dir/scene.json" -o "$dir/x.exr"
expect 2 "mesh.off: not a regular file \(a FIFO\)" render "$dir/uses_mesh.json" -o "$dir/x.exr"
expect 2 "texture.png: not a regular file \(a FIFO\)" render "$dir/uses_texture.json" -o "$dir/x.exr"
expect 4 "image.exr: not a regular file \(a FIFO\)" diff "$dir/image.exr" "$dir/image.exr"
echo ok
