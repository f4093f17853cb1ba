#!/usr/bin/env bash
# tools/memory_cases.sh [--write] [GLINT] -- issue 26's memory cases at their full size, each
# run once under /usr/bin/time -v: what glint does with it (the budget's refusal, exit 2, or
# the run), glint's own estimate of what it needs, the peak resident set it really took, and
# the time. Prints a Markdown table on stdout (progress on stderr); --write also puts it in
# docs/limits.md's "memory-cases" section (tools/doc_section.py).
#
# The estimate is the figure glint states when it refuses a run: a render's "(N bytes; image
# ...)" under --max-memory 64K, a JSON document's "(N bytes: ...)" plus "the N bytes the run
# holds" under a budget just too small for it. A refused run's own peak is what refusing cost;
# its estimate is checked against the peak of the same command allowed to run (the row
# before it). `est/RSS` must be within 25 % (the issue's bound; tests/cli/memory_estimate.sh
# checks the same at sizes a test suite can afford).
#
# Needs about 9 GB of free memory (the largest run, a 4096 x 4096 sphere with highlights) and
# 4 GB of disk for a sparse file that takes none; takes 10 to 20 minutes on 2 cores. Scratch:
# build/memory-cases/ (removed at the end). Run it under nice on a shared machine.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
write=0
[ "${1:-}" = --write ] && { write=1; shift; }
glint=$(realpath "${1:-$root/build/glint}")
dir="$root/build/memory-cases"
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
failures=0
rows=()
load_start=$(cut -d' ' -f1-3 /proc/loadavg)

# run NAME ARGS...: one run under time -v; sets rc, rss (bytes), secs, msg (the first line
# of stderr that says what happened, shortened).
run() {
  local name=$1; shift
  echo "memory_cases: $name: $*" >&2
  /usr/bin/time -v -o time.txt "$@" >out.txt 2>err.txt
  rc=$?
  rss=$(( $(sed -n 's/^\s*Maximum resident set size (kbytes): //p' time.txt) * 1024 ))
  secs=$(sed -n 's/^\s*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' time.txt |
    awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; printf "%.1f", s }')
  # time -v appends "Command exited with non-zero status N" to its own file, not to stderr.
  # A port check's verdict is on stdout. A JSON pointer 64 deep is shown as its first and
  # last steps.
  msg=$(cat err.txt out.txt | grep -v '^\s*$' | grep -iv 'progress\|^glint render: frame' |
    head -1 | sed -E "s|$dir/||g; s#(/0){3,}#/0/…/0#g; s/ \([0-9]+ bytes; [^)]*\)//;
      s/^(FAIL [a-z_]+) \([^)]*\) \[[^]]*\]/\1/; s/\\|/\\\\|/g" | cut -c1-150)
  [ ${#msg} -lt 150 ] || msg="$msg…"
  [ -n "$msg" ] || msg=$([ "$rc" = 0 ] && echo "(ran)" || echo "(nothing said)")
  echo "memory_cases:   exit $rc, peak RSS $rss bytes, $secs s: $msg" >&2
}
# render_estimate SCENE ARGS...: glint's estimate of a render (bytes), from its refusal.
render_estimate() {
  "$glint" render "$@" --max-memory 64K 2>&1 |
    sed -n 's/.*needs about .* (\([0-9]*\) bytes; image.*/\1/p'
}
# document_estimate BUDGET COMMAND...: a JSON document's need plus what the run holds.
document_estimate() {
  local budget=$1; shift
  local out need held
  out=$("$@" --max-memory "$budget" 2>&1)
  need=$(sed -n 's/.*this document needs about .* in memory (\([0-9]*\) bytes:.*/\1/p' <<<"$out")
  held=$(sed -n 's/.*less the \([0-9]*\) bytes the run holds.*/\1/p' <<<"$out")
  [ -n "$need" ] && echo $((need + ${held:-0}))
}
gb() { python3 -c "b = $1; print(f'{b / 2**30:.2f} GiB' if b >= 2**30 else f'{b / 2**20:.0f} MiB')"; }
# row CASE ESTIMATE|- [CHECKED]: a table row from the last run; CHECKED=1 holds the estimate
# to 25 % of this run's peak.
row() {
  local case=$1 est=$2 check=${3:-0} ratio="–" estgb="–"
  if [ "$est" != - ]; then
    estgb=$(gb "$est")
    if [ "$check" = 1 ]; then
      ratio=$(python3 -c "print(f'{$est / $rss:.2f}')")
      python3 -c "import sys; sys.exit(0 if abs($est / $rss - 1) <= 0.25 else 1)" || {
        echo "memory_cases: $case: estimate / peak RSS $ratio is outside 25 %" >&2
        failures=$((failures + 1))
      }
    fi
  fi
  rows+=("| $case | $rc | $msg | $estgb | $(gb "$rss") | $ratio | $secs |")
}

scene() { echo "{\"mesh\": $1${2:+, $2}}"; }
scene '{"procedural": "sphere", "resolution_u": 4096, "resolution_v": 4096}' > sphere.json
scene '{"procedural": "sphere", "resolution_u": 4096, "resolution_v": 4096}' '"highlights": {}' \
  > sphere_hl.json
scene '{"procedural": "icosphere", "subdivisions": 10}' > ico.json
scene '{"procedural": "icosphere", "subdivisions": 10}' '"highlights": {}' > ico_hl.json
scene '{"procedural": "sphere"}' > small.json
echo "memory_cases: scene sizes: sphere.json $(stat -c %s sphere.json) bytes," \
  "sphere_hl.json $(stat -c %s sphere_hl.json) bytes" >&2

est=$(render_estimate sphere.json -o m.exr)
run "sphere 4096" "$glint" render sphere.json -o m.exr --png m.png
row "\`sphere\` 4096 x 4096 ($(stat -c %s sphere.json)-byte scene)" "$est" 1
run "sphere 4096, 512M" "$glint" render sphere.json -o m.exr --png m.png --max-memory 512M
row "the same, \`--max-memory 512M\`" "$est"
est=$(render_estimate sphere_hl.json -o m.exr)
run "sphere 4096, highlights" "$glint" render sphere_hl.json -o m.exr --png m.png
row "\`sphere\` 4096 x 4096, highlights" "$est" 1
est=$(render_estimate ico.json -o m.exr)
run "icosphere 10" "$glint" render ico.json -o m.exr --png m.png
row "\`icosphere\` subdivisions 10" "$est" 1
est=$(render_estimate ico_hl.json -o m.exr)
run "icosphere 10, highlights" "$glint" render ico_hl.json -o m.exr --png m.png
row "\`icosphere\` subdivisions 10, highlights" "$est" 1

# A 60 MB scene of nested '[': refused at depth 65 while it is parsed.
python3 -c "import sys; sys.stdout.write('{\"mesh\": {\"procedural\": \"sphere\"}, \"x\": ' + '[' * 60000000 + '}')" \
  > nested.json
run "60 MB nested scene" "$glint" render nested.json -o m.exr
row "60 MB scene of nested \`[\`" -
# The same size, flat: 20 million values, read whole (then refused: a comment is a string).
python3 -c "import sys; sys.stdout.write('{\"mesh\": {\"procedural\": \"sphere\"}, \"comment\": [' + ','.join(['[]'] * 20000000) + ']}')" \
  > flat.json
est=$(document_estimate 256M "$glint" render flat.json -o m.exr)
run "60 MB flat scene" "$glint" render flat.json -o m.exr
row "60 MB scene of 20 M values" "${est:--}" 1

# A candidate's projectors.json of 77 and 120 MB under port check (table_knot's, repeated).
for mb in 77 120; do
  rm -rf cand; mkdir -p cand/table_knot
  cp "$root/golden/table_knot/image.exr" cand/table_knot/
  python3 - "$root/golden/table_knot/projectors.json" cand/table_knot/projectors.json "$mb" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
p = j["projectors"]
def text(n):  # the document with n projectors (the golden's, repeated), indented
    j["projectors"] = (p * (n // len(p) + 1))[:n]
    return json.dumps(j, indent=1)
n = 100 * len(p)
n = int(n * int(sys.argv[3]) * 10**6 / len(text(n)))  # about MB megabytes
open(sys.argv[2], "w").write(text(n))
EOF
  size=$(stat -c %s cand/table_knot/projectors.json)
  # A budget over the text's size and under the built document's.
  est=$(document_estimate $((size * 5 / 4)) "$glint" port check --candidate cand --golden "$root/golden" --only table_knot)
  run "port check, $mb MB" "$glint" port check --candidate cand --golden "$root/golden" --only table_knot
  row "\`port check\`, projectors.json of $((size / 1000000)) MB" "${est:--}" 1
done
rm -rf cand

# 16384 x 16384 under a 4 GB address space: the budget's refusal (3/4 of RLIMIT_AS); then the
# same run without the limit, whose peak the estimate is held to.
est=$(render_estimate small.json -o m.exr --size 16384x16384)
run "16384, prlimit" prlimit --as=4000000000 "$glint" render small.json -o m.exr --png m.png --size 16384x16384
row "\`--size 16384x16384\` under \`prlimit --as=4000000000\`" "$est"
run "16384" "$glint" render small.json -o m.exr --png m.png --size 16384x16384
row "\`--size 16384x16384\`" "$est" 1
rm -f m.exr m.png

# A 3 GB sparse .off (zeros, no newline).
truncate -s 3G sparse.off
scene '{"file": "sparse.off"}' > sparse.json
run "3 GB sparse .off" "$glint" render sparse.json -o m.exr
row "3 GB sparse \`.off\`" -
rm -f sparse.off

table=$(
  echo "| case | exit | what glint says (first line) | estimate | peak RSS | est/RSS | seconds |"
  echo "|---|---:|---|---:|---:|---:|---:|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Measured $(date -u '+%F %H:%M') UTC at $(git -C "$root" rev-parse --short HEAD), glint's default" \
    "threads, on $(nproc) cores of $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)" \
    "with $(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1048576)) GiB; load averages" \
    "$load_start at the start, $(cut -d' ' -f1-3 /proc/loadavg) at the end."
)
echo "$table"
if [ "$write" = 1 ]; then
  python3 - "$root/docs/limits.md" "$table" <<'EOF'
import sys
sys.path.insert(0, sys.argv[1].rsplit("/docs/", 1)[0] + "/tools")
from doc_section import replace_section
if not replace_section(sys.argv[1], "memory-cases", sys.argv[2] + "\n"):
    sys.exit("memory_cases: docs/limits.md has no memory-cases section")
EOF
fi
cd "$root" && rm -rf "$dir"
[ "$failures" -eq 0 ] || { echo "memory_cases: $failures estimate(s) outside 25 %" >&2; exit 1; }
