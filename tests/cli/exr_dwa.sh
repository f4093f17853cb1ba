#!/usr/bin/env bash
# exr_dwa.sh GLINT SCRATCH: a DWAA or DWAB EXR is read through the OpenImageIO module (issue 26:
# "DWA/A decompression not yet implemented in C", FILE ERROR, exit 4 at e223b93). Each is
# compared with OpenImageIO's own values of it (oiiotool's ZIP float copy of the file) at
# max error 0, on a gradient of 1 to 4 channels, scanline and tiled. Skips (77) without
# oiiotool or the module.
set -u
glint=$1 dir=$2
command -v oiiotool >/dev/null || { echo "exr_dwa.sh: skipped: no oiiotool"; exit 77; }
[ -f "$(dirname "$glint")/glint_oiio.so" ] || { echo "exr_dwa.sh: skipped: no glint_oiio.so"; exit 77; }
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir" || exit 1
for c in dwaa dwab; do
  for n in 1 3 4; do
    for layout in scanline tiled; do
      tile=(); [ "$layout" = tiled ] && tile=(--tile 32 32)
      f=$c-$n-$layout
      oiiotool --pattern fill:topleft=0.1,0.2,0.3,1:topright=0.9,0.5,0.1,0.5:bottomleft=0,1,0.5,0.2:bottomright=2,0.1,0.7,1 96x80 4 \
        --ch $(seq -s, 0 $((n - 1))) -d half --compression "$c" "${tile[@]}" -o "$f.exr" || exit 1
      oiiotool "$f.exr" -d float --compression zip -o "$f-oiio.exr" || exit 1
      out=$("$glint" diff "$f.exr" "$f-oiio.exr" --fail 0 --failrel 0 2>&1); rc=$?
      echo "$f: exit $rc: $(head -1 <<<"$out")"
      [ "$rc" -eq 0 ] || { echo "$out"; echo "exr_dwa.sh: $f: glint's read differs from OpenImageIO's"; exit 1; }
    done
  done
done
echo "exr_dwa.sh: ok"
