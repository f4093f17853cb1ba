#!/usr/bin/env bash
# tests/ci/make_package.sh BUILD SCRATCH -- the glint package the CI templates' jobs install
# (SCRATCH/glint.deb, by cpack from BUILD) and the same unpacked (SCRATCH/root: the
# Kubernetes image's installed glint).
set -euo pipefail
build=$(cd "$1" && pwd) scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
(cd "$build" && cpack -G DEB -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1) ||
  { tail -20 "$scratch/cpack.log" >&2; exit 1; }
mv "$scratch"/pkg/glint_*.deb "$scratch/glint.deb"
dpkg -x "$scratch/glint.deb" "$scratch/root"
echo "make_package.sh: $scratch/glint.deb"
