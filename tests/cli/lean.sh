#!/usr/bin/env bash
# lean.sh GLINT SOURCE SCRATCH -- issue 17: what a run does not need is not loaded.
#  1. build/glint does not link OpenImageIO (readelf: no NEEDED entry).
#  2. render (EXR and PNG), diff (EXR and PNG) and golden check never map OpenImageIO or the
#     glint_oiio module: the dynamic loader's own log (LD_DEBUG=files) lists every object a
#     process opens, and GLINT_OIIO_MODULE points at nothing, so an attempt would fail too.
#  3. a scene whose texture is a TIFF or a JPEG does load the module, and renders the same
#     pixels as the same texture in PNG (the JPEG's decoded pixels, written as PNG).
#  4. output files are reproducible: two renders at different times and thread counts give
#     byte-identical EXR and PNG files (cmp).
#  5. `glint --help` maps only the C libraries every run needs (OpenEXR's C core, libpng, zlib,
#     libm, libc): not libstdc++.so (the executable has the C++ runtime inside), not OpenEXR's
#     C++ library (Iex, IlmThread, Imath). Each of those cost about a millisecond of every
#     process's start (README "Start-up"). A sanitizer build links the shared runtimes, and
#     its instrumented CGAL code keeps references to GMP and MPFR that the release build's
#     linker drops; there only the OpenEXR part is checked.
set -eu
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "lean.sh: $*" >&2; exit 1; }

if readelf -d "$glint" | grep NEEDED | grep -qi openimageio; then
  fail "$glint links OpenImageIO: $(readelf -d "$glint" | grep -i openimageio)"
fi

LD_DEBUG=files LD_DEBUG_OUTPUT="$dir/ld.help" "$glint" --help >/dev/null || fail "--help failed"
ls "$dir"/ld.help.* >/dev/null 2>&1 || fail "no loader log for --help (LD_DEBUG unsupported?)"
opened=$(grep -ho 'file=[^ ]*' "$dir"/ld.help.* | sed 's/^file=//' | sort -u)
[ -n "$opened" ] || fail "--help: the loader's log names no object"
if readelf -d "$glint" | grep NEEDED | grep -qE 'libasan|libubsan'; then
  allowed='^(libOpenEXRCore-[0-9_]+\.so\.[0-9]+|libpng16\.so\.16|libz\.so\.1|libm\.so\.6|libc\.so\.6|libstdc\+\+\.so\.6|libgcc_s\.so\.1|libasan\.so\.[0-9]+|libubsan\.so\.[0-9]+|libgmp\.so\.10|libgmpxx\.so\.4|libmpfr\.so\.6)$'
else
  allowed='^(libOpenEXRCore-[0-9_]+\.so\.[0-9]+|libpng16\.so\.16|libz\.so\.1|libm\.so\.6|libc\.so\.6)$'
fi
for f in $opened; do
  grep -qE "$allowed" <<<"$(basename "$f")" || fail "--help maps $f, which a run that only prints its usage does not need"
done

# Runs "$@" with the loader's log in $dir/ld.<name>.*, the module pointed at nothing.
logged() {
  local name=$1; shift
  GLINT_OIIO_MODULE="$dir/no-such-module.so" LD_DEBUG=files LD_DEBUG_OUTPUT="$dir/ld.$name" "$@" ||
    fail "$name failed (exit $?) with the module pointed at nothing: $*"
}
mapped_oiio() { grep -lE 'OpenImageIO|glint_oiio' "$dir"/ld."$1".* 2>/dev/null || true; }

scene=$src/scenes/fig6_sphere_circle.json
logged render "$glint" render "$scene" -o "$dir/a.exr" --png "$dir/a.png" --threads 1 >/dev/null
sleep 1.1  # a second later, another thread count: the same bytes
logged render-again "$glint" render "$scene" -o "$dir/b.exr" --png "$dir/b.png" --threads 3 >/dev/null
cmp "$dir/a.exr" "$dir/b.exr" || fail "two renders give different EXR bytes"
cmp "$dir/a.png" "$dir/b.png" || fail "two renders give different PNG bytes"
logged diff-exr "$glint" diff "$dir/a.exr" "$dir/b.exr" --fail 0 --warn 0 >/dev/null
logged diff-png "$glint" diff "$dir/a.png" "$dir/b.png" --fail 0 --warn 0 -o "$dir/heat.png" >/dev/null
(cd "$src" && logged golden "$glint" golden check --only fig6_sphere_circle,table_knot >/dev/null)
for run in render render-again diff-exr diff-png golden; do
  ls "$dir"/ld."$run".* >/dev/null 2>&1 || fail "no loader log for $run (LD_DEBUG unsupported?)"
  [ -z "$(mapped_oiio $run)" ] || fail "$run mapped OpenImageIO: $(grep -hE 'OpenImageIO|glint_oiio' "$dir"/ld.$run.* | head -3)"
done

# A texture in TIFF, in JPEG, and the same pixels in PNG; oiiotool (openimageio-tools) makes them.
tex=$dir/tex.png
cp "$dir/a.png" "$tex"
oiiotool "$tex" -o "$dir/tex.tif" -o "$dir/tex.jpg"
oiiotool "$dir/tex.jpg" -o "$dir/tex-of-jpg.png"
for t in tex.png tex.tif tex.jpg tex-of-jpg.png; do
  sed -e "s/\"texture\": \"circle\"/\"texture\": \"$t\"/" "$scene" > "$dir/scene-$t.json"
  grep -q "\"$t\"" "$dir/scene-$t.json" || fail "could not make the scene with texture $t"
done
"$glint" render "$dir/scene-tex.png.json" -o "$dir/with-png.exr" >/dev/null
LD_DEBUG=files LD_DEBUG_OUTPUT="$dir/ld.tiff" "$glint" render "$dir/scene-tex.tif.json" -o "$dir/with-tif.exr" >/dev/null
grep -qE 'glint_oiio\.so' "$dir"/ld.tiff.* || fail "a TIFF texture did not load glint_oiio.so"
grep -qE 'libOpenImageIO' "$dir"/ld.tiff.* || fail "a TIFF texture did not load OpenImageIO"
"$glint" diff "$dir/with-png.exr" "$dir/with-tif.exr" --fail 0 --warn 0 || fail "TIFF texture renders differently from PNG"
"$glint" render "$dir/scene-tex-of-jpg.png.json" -o "$dir/with-jpg-png.exr" >/dev/null
"$glint" render "$dir/scene-tex.jpg.json" -o "$dir/with-jpg.exr" >/dev/null
"$glint" diff "$dir/with-jpg-png.exr" "$dir/with-jpg.exr" --fail 0 --warn 0 || fail "JPEG texture renders differently from its PNG"
# ... and the texture matters: without it the picture differs.
if "$glint" diff "$dir/a.exr" "$dir/with-png.exr" --fail 0 --warn 0 >/dev/null; then
  fail "the texture made no difference to the render"
fi

# The module missing: one line naming the file, the format and the package; exit 2.
set +e
out=$(GLINT_OIIO_MODULE="$dir/no-such-module.so" "$glint" render "$dir/scene-tex.tif.json" -o "$dir/x.exr" 2>&1); rc=$?
set -e
[ "$rc" -eq 2 ] || fail "module missing: exit $rc, wanted 2 ($out)"
[ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] || fail "module missing: not one line: $out"
grep -qE 'tex\.tif: reading a TIFF file needs glint.s OpenImageIO module, which is not installed .*libopenimageio2\.4' <<<"$out" ||
  fail "module missing: unexpected message: $out"
[ ! -e "$dir/x.exr" ] || fail "module missing: an output was written"
echo "lean: no OpenImageIO for EXR/PNG runs; TIFF and JPEG textures through the module, same pixels"
