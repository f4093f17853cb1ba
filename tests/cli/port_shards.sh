#!/usr/bin/env bash
# port_shards.sh GLINT GOLDEN CANDIDATE SCRATCH: two shards of one port check write one
# --report folder (the candidate fails one scene, in shard 1 or 2); neither part may be lost
# or overwritten, `glint report merge` must say FAILED (exit 1) and never "all passed", and
# merging one shard alone must say INCOMPLETE (exit 1).
set -u
glint=$1 golden=$2 candidate=$3 scratch=$4
fail() { echo "port_shards.sh: $*" >&2; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"
# Every golden scene is checked; the candidate fails one of them.
n=$(find "$golden" -mindepth 1 -maxdepth 1 -type d | wc -l)
codes=""
for k in 1 2; do
  "$glint" port check --candidate "$candidate" --golden "$golden" --shard $k/2 \
    --report "$scratch/report" --junit "$scratch/junit-$k.xml" > "$scratch/out-$k.txt"
  codes="$codes $?"
done
[ "$codes" = " 1 0" ] || [ "$codes" = " 0 1" ] || fail "shard exit codes$codes, wanted one 1 and one 0"
for k in 1 2; do
  [ -f "$scratch/report/report-$k-of-2.json" ] || fail "report-$k-of-2.json missing"
  [ -f "$scratch/report/index-$k-of-2.html" ] || fail "index-$k-of-2.html missing"
done
[ -e "$scratch/report/index.html" ] && fail "a shard wrote index.html (a whole run's page)"
grep -q '<failure type="FAIL"' "$scratch"/junit-*.xml || fail "no JUnit failure"
out=$("$glint" report merge "$scratch/report"); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "merge exit code $rc, wanted 1"
grep -q "^FAILED: $((n - 1)) of $n scenes passed, from 2 part" <<<"$out" || fail "merge summary"
grep -q 'all [0-9]* scenes passed' "$scratch/report/index.html" && fail "merged page says all passed"
grep -q "1 of $n scenes failed" "$scratch/report/index.html" || fail "merged page lacks the failure"
mkdir -p "$scratch/one"
cp "$scratch/report/report-2-of-2.json" "$scratch/one/"
out=$("$glint" report merge "$scratch/one"); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "one-shard merge exit code $rc, wanted 1"
grep -q '^INCOMPLETE: shard 1 of 2 is missing' <<<"$out" || fail "one-shard merge not INCOMPLETE"
grep -q 'all [0-9]* scenes passed' "$scratch/one/index.html" && fail "partial page says all passed"
echo "port_shards.sh: ok"
