#!/usr/bin/env bash
# hostile_sparse.sh GLINT SCRATCH: a 2 GB sparse .off (zeros, no newline) is refused from what
# its first line costs, not read to the end: at e223b93 it read for 3 to 11 s (a minute on a
# loaded machine) to 2.1 GB (6 GB here) and then said "empty file". Exit 2, the file and line
# named, in bounded time and memory.
set -u
glint=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir"
truncate -s 2G "$dir/sparse.off"
echo "{\"mesh\": {\"file\": \"sparse.off\"}}" > "$dir/sparse.json"
start=$(date +%s%N)
out=$(/usr/bin/time -f "peak %M KiB" "$glint" render "$dir/sparse.json" -o "$dir/x.exr" 2>&1); rc=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
kib=$(sed -n 's/^peak \([0-9]*\) KiB$/\1/p' <<<"$out")
rm -f "$dir/sparse.off"
echo "$out"
echo "exit $rc in $ms ms, peak $kib KiB"
[ "$rc" -eq 2 ] || { echo "hostile_sparse.sh: exit $rc, wanted 2" >&2; exit 1; }
grep -q "sparse.off: line 1: longer than 16 MiB: not a text mesh file" <<<"$out" ||
  { echo "hostile_sparse.sh: wrong message" >&2; exit 1; }
[ "$ms" -lt 10000 ] || { echo "hostile_sparse.sh: took $ms ms" >&2; exit 1; }
[ "$kib" -lt 200000 ] || { echo "hostile_sparse.sh: peak $kib KiB" >&2; exit 1; }
echo "hostile_sparse.sh: ok"
