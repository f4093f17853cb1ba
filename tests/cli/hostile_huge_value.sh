#!/usr/bin/env bash
# hostile_huge_value.sh GLINT SCRATCH: a huge value or key (8 MiB here; the issue's was 50 MB)
# is quoted capped in the one-line error, never echoed whole.
set -u
glint=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir"
big=$(head -c 8388608 /dev/zero | tr '\0' x)
printf '{"mesh": {"procedural": "sphere"}, "material": {"shading": "%s"}}' "$big" > "$dir/value.json"
printf '{"mesh": {"procedural": "sphere"}, "%s": 1}' "$big" > "$dir/key.json"
for f in value key; do
  out=$("$glint" render "$dir/$f.json" -o "$dir/x.exr" 2>&1); rc=$?
  echo "${out:0:300}"
  [ "$rc" -eq 2 ] || { echo "$f: exit $rc, wanted 2" >&2; exit 1; }
  [ "${#out}" -lt 400 ] || { echo "$f: message of ${#out} bytes" >&2; exit 1; }
  grep -q "(8388608 bytes)" <<<"$out" || { echo "$f: the cap does not say the size" >&2; exit 1; }
done
echo ok
