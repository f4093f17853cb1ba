#!/usr/bin/env bash
# bad_images.sh GLINT SOURCE SCRATCH -- each bad image file met by glint gives one line naming
# the file and the reason, and the documented exit code: 2 for a texture (bad input), 4
# (FILE ERROR) for glint diff. None of them loads OpenImageIO, and none takes long or much
# memory: the run is capped at 2 GiB of address space (the 20000x20000 PNG
# would need 4.5 GiB as float). Not in a sanitizer build (GLINT_SANITIZE=1 from ctest):
# ASan's shadow alone reserves terabytes of address space, so there the cap is off and only
# the time limit holds.
set -eu
glint=$1 src=$2 dir=$3
cap=2097152  # KiB
if [ -n "${GLINT_SANITIZE:-}" ]; then
  cap=unlimited
  echo "bad_images.sh: sanitizer build: no address-space cap (ASan's shadow needs terabytes)"
fi
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "bad_images.sh: $*" >&2; exit 1; }
scene=$src/scenes/fig6_sphere_circle.json

"$glint" render "$scene" -o "$dir/good.exr" --png "$dir/good.png" >/dev/null
head -c 2000 "$dir/good.exr" > "$dir/cut.exr"
head -c 300 "$dir/good.png" > "$dir/cut.png"
printf 'not an image' > "$dir/text.png"
mkfifo "$dir/fifo.png"
python3 - "$dir/claims-20000.png" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 20000, 20000, 8, 2, 0, 0, 0)) \
    + chunk(b"IDAT", zlib.compress(bytes(4))) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
[ "$(stat -c %s "$dir/claims-20000.png")" -eq 69 ] || fail "the crafted PNG is not 69 bytes"

# expect CODE REGEX ARGS...: one line of output matching REGEX, exit CODE, within 10 s.
expect() {
  local code=$1 regex=$2; shift 2
  set +e
  out=$(ulimit -v "$cap"; GLINT_OIIO_MODULE="$dir/no-such-module.so" timeout 10 "$glint" "$@" 2>&1); rc=$?
  set -e
  [ "$rc" -eq "$code" ] || fail "glint $*: exit $rc, wanted $code: $out"
  grep -qE -- "$regex" <<<"$out" || fail "glint $*: output does not match /$regex/: $out"
}
for f in cut.exr cut.png text.png claims-20000.png fifo.png /dev/zero; do
  case $f in /*) path=$f ;; *) path=$dir/$f ;; esac
  sed -e "s#\"texture\": \"circle\"#\"texture\": \"$path\"#" "$scene" > "$dir/scene.json"
  case $f in
    cut.exr) why='corrupt OpenEXR' ;;
    cut.png) why='corrupt PNG: the file ends early' ;;
    text.png) why='not a PNG file' ;;
    claims-20000.png) why="PNG declares 20000x20000 pixels of 3 channels, over glint's image memory budget" ;;
    fifo.png) why='not a regular file \(a FIFO\)' ;;
    /dev/zero) why='not a regular file \(a character device\)' ;;
  esac
  expect 2 "$(basename "$path"): $why" render "$dir/scene.json" -o "$dir/out.exr"
  [ "$(wc -l <<<"$out")" -eq 1 ] || fail "texture $f: more than one line: $out"
  # Against a file of the same kind: glint diff refuses a PNG against an EXR before reading.
  ref=$dir/good.exr
  case "$path" in *.png) ref=$dir/good.png ;; esac
  expect 4 "^FILE ERROR: .*$(basename "$path"): $why" diff "$ref" "$path"
done
# The kept image fuzz findings (tests/fuzz/regressions/image: the first byte picks the
# extension, even .exr, odd .png; the rest is the file): one line naming the file, as a
# texture and to glint diff.
for f in "$src"/tests/fuzz/regressions/image/*; do
  ext=exr
  [ $(( $(od -An -tu1 -N1 "$f") % 2 )) -eq 1 ] && ext=png
  path=$dir/finding-$(basename "$f").$ext
  tail -c +2 "$f" > "$path"
  sed -e "s#\"texture\": \"circle\"#\"texture\": \"$path\"#" "$scene" > "$dir/scene.json"
  why='(corrupt (OpenEXR|PNG)|(OpenEXR|PNG) declares|not a PNG)'
  expect 2 "$(basename "$path"): $why" render "$dir/scene.json" -o "$dir/out.exr"
  [ "$(wc -l <<<"$out")" -eq 1 ] || fail "texture $f: more than one line: $out"
  expect 4 "^FILE ERROR: .*$(basename "$path"): $why" diff "$dir/good.$ext" "$path"
done
[ ! -e "$dir/out.exr" ] || fail "a failed render wrote its output"
echo "bad images: one line each, exit 2 (texture) and 4 (diff)"
