#!/usr/bin/env bash
# hostile_psnr.sh GLINT DATA SCRATCH: images at +3.4e38 and -3.4e38 differ by 6.8e38, more
# than float holds; the figures must stay finite and PSNR must not read "identical".
set -u
glint=$1 data=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
"$glint" render "$data/background_plus_max.json" -o "$dir/p.exr" || exit 1
"$glint" render "$data/background_minus_max.json" -o "$dir/m.exr" || exit 1
out=$("$glint" diff "$dir/p.exr" "$dir/m.exr"); rc=$?
echo "$out"
[ "$rc" -eq 1 ] || { echo "exit $rc, wanted 1 (fail)" >&2; exit 1; }
grep -q "mean error: 4.46249994e+38" <<<"$out" || { echo "mean error not finite" >&2; exit 1; }
grep -q "max error:  6.7999999e+38" <<<"$out" || { echo "max error not finite" >&2; exit 1; }
if grep -qE "inf|identical" <<<"$out"; then echo "an infinity or 'identical' in the figures" >&2; exit 1; fi
echo ok
