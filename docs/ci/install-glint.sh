#!/usr/bin/env bash
# docs/ci/install-glint.sh DEB DEST -- installs the glint package DEB for a CI job without a
# package manager's state: the Debian packages it depends on (its Depends, and libcgal-demo,
# whose meshes some scenes use) are installed with apt-get where missing (a fresh debian:12
# container, as root), then the package is unpacked into DEST with `dpkg -x`, so DEST/usr/bin
# holds glint. Prints DEST/usr/bin; put it on PATH.
set -euo pipefail
deb=$1 dest=$2
needed=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed -E 's/^ *//; s/ .*//' | grep -v '^$')
missing=()
for p in $needed libcgal-demo; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-glint: apt-get install ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
rm -rf "$dest"
dpkg -x "$deb" "$dest"
"$dest/usr/bin/glint" --version >&2
echo "$dest/usr/bin"
