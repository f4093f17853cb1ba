#!/usr/bin/env bash
# tests/install/package.sh BUILD SOURCE SCRATCH -- `cpack -G DEB` of BUILD, its control fields
# (Depends: the packages of the libraries glint loads; the OpenImageIO module's and the GLSL
# ports' in Recommends, not in Depends), and the package unpacked into a scratch root with
# `dpkg -x` (no root, no dpkg database): from there glint --help, --version, glint diff of two
# EXRs per value and by FLIP, and where the module was built, a TIFF pair read through
# the module from the unpacked tree's lib/glint/ (the dynamic loader's log says which file).
set -euo pipefail
build=$(cd "$1" && pwd) src=$2 scratch=$3
fail() { echo "package.sh: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
(cd "$build" && cpack -G DEB -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1) ||
  { tail -30 "$scratch/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb=$(ls "$scratch"/pkg/glint_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
recommends=$(dpkg-deb -f "$deb" Recommends)
echo "Depends: $depends"
echo "Recommends: $recommends"
echo "Suggests: $(dpkg-deb -f "$deb" Suggests)"
for p in libc6 libopenexr libpng16-16; do
  grep -q "$p" <<<"$depends" || fail "Depends lacks $p"
done
grep -q openimageio <<<"$depends" && fail "OpenImageIO is in Depends: glint runs without it"
oiio=no
if [ -f "$build/glint_oiio.so" ]; then
  oiio=yes
  grep -q libopenimageio <<<"$recommends" || fail "Recommends lacks OpenImageIO (the module)"
fi
if [ -x "$build/glint-gl" ]; then
  grep -q libegl <<<"$recommends" || fail "Recommends lacks EGL (the GLSL port)"
fi
if [ -x "$build/glint-vk" ]; then
  grep -q libvulkan <<<"$recommends" || fail "Recommends lacks the Vulkan loader (the Vulkan port)"
  grep -q libvulkan <<<"$depends" && fail "the Vulkan loader is in Depends: glint runs without it"
fi

root=$scratch/root
dpkg -x "$deb" "$root"
glint=$root/usr/bin/glint
[ -x "$glint" ] || fail "no usr/bin/glint in the package"
"$glint" --help | grep -q "usage: glint COMMAND" || fail "glint --help from the package"
"$glint" --version | grep -q "^glint 0.1" || fail "glint --version from the package"
exr=$src/golden/table_knot/image.exr
"$glint" diff "$exr" "$exr" | grep -q "^PASS" || fail "glint diff from the package"
"$glint" diff "$exr" "$exr" --metric flip | grep -q "mean: *0$" || fail "glint diff --metric flip"
[ -f "$root/usr/lib/cmake/glint/glintConfig.cmake" ] || fail "no CMake package in the .deb"
for port in glint-gl glint-vk; do
  if [ -x "$build/$port" ]; then
    [ -x "$root/usr/bin/$port" ] || fail "no usr/bin/$port in the package"
    "$root/usr/bin/$port" --help 2>&1 | grep -q "$port" || fail "$port --help from the package"
  fi
done
if [ $oiio = yes ] && command -v oiiotool >/dev/null; then
  [ -f "$root/usr/lib/glint/glint_oiio.so" ] || fail "no lib/glint/glint_oiio.so in the package"
  oiiotool "$exr" --ch R,G,B -d uint8 -o "$scratch/a.tif"
  LD_DEBUG=files LD_DEBUG_OUTPUT="$scratch/ld" "$glint" diff "$scratch/a.tif" "$scratch/a.tif" \
    >"$scratch/tif.txt" || fail "glint diff of two TIFFs from the package: $(cat "$scratch/tif.txt")"
  grep -qF "$root/usr/lib/glint/glint_oiio.so" "$scratch"/ld.* ||
    fail "the TIFFs were not read through the package's own lib/glint/glint_oiio.so"
fi
echo "package.sh: $(basename "$deb") runs from $root"
