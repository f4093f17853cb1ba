#!/usr/bin/env bash
# golden_temporaries.sh GLINT SOURCE SCRATCH: a temporary left by a killed `golden update` is
# reported by `golden check` and removed by `golden update`.
set -u
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir/golden"
cp -r "$src/golden/manifest.json" "$src/golden/sphere_phong" "$dir/golden/"
stale="$dir/golden/sphere_phong/.image.exr.glint-tmp-17567-0"
head -c 1000 /dev/zero > "$stale"
out=$("$glint" golden check --scenes "$src/scenes" --golden "$dir/golden" --only sphere_phong 2>&1); rc=$?
echo "$out"
[ "$rc" -eq 0 ] || { echo "check: exit $rc" >&2; exit 1; }
grep -q "stale temporary $stale" <<<"$out" || { echo "check did not report the temporary" >&2; exit 1; }
out=$("$glint" golden update --scenes "$src/scenes" --golden "$dir/golden" --only sphere_phong 2>&1); rc=$?
echo "$out"
[ "$rc" -eq 0 ] || { echo "update: exit $rc" >&2; exit 1; }
grep -q "removed stale temporary $stale" <<<"$out" || { echo "update did not say so" >&2; exit 1; }
[ ! -e "$stale" ] || { echo "the temporary is still there" >&2; exit 1; }
echo ok
