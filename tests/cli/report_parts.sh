#!/usr/bin/env bash
# report_parts.sh GLINT SCRATCH: `glint report merge` reads only checked parts and joins only
# the N parts of one run (src/golden/report_part.h, run_identity.h). Issue 26's forged parts
# and issue 24's two-candidate merge, each refused; a real two-shard run still merges.
#  - a part of nothing ("selected": 0, "scenes": []), shards 1 of 0 and -1 of -1, a renamed
#    scene, a scene without prepare_ms (an nlohmann assertion), "count": 2000000000 (3.6 GB,
#    then bad_alloc), a part 30,000 and 100,000 deep (2 GB and a 1.8 GB report, SIGSEGV):
#    exit 2, naming the file and the place, in bounded time and memory;
#  - shards of two runs (another --scenes folder, another manifest): INCOMPLETE, exit 1.
# KEEP_GOING=1 runs every case and counts the failures.
set -u
glint=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
. "$(dirname "${BASH_SOURCE[0]}")/fail_counting.sh"
expect() {  # CODE REGEX ARGS...
  local code=$1 regex=$2; shift 2
  out=$( { /usr/bin/time -f "peak %M KiB" timeout 20 "$glint" "$@"; } 2>&1); rc=$?
  echo "glint $* -> $rc: $out" | head -c 800; echo
  if [ "$rc" -ne "$code" ]; then fail "glint $*: exit $rc, wanted $code"; return; fi
  grep -qE -- "$regex" <<<"$out" || fail "glint $*: output does not match /$regex/"
  kib=$(sed -n 's/^peak \([0-9]*\) KiB$/\1/p' <<<"$out" | tail -1)
  [ -z "$kib" ] || [ "$kib" -lt 400000 ] || fail "glint $*: peak RSS $kib KiB"
}
# A part as JSON, edited by a Python expression on `j` (the document), into DIR/FILE.
forge() {  # SOURCE DEST EXPRESSION
  python3 - "$1" "$2" "$3" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
exec(sys.argv[3])
import os
os.makedirs(os.path.dirname(sys.argv[2]) or ".", exist_ok=True)
json.dump(j, open(sys.argv[2], "w"), indent=1)
EOF
}

# Three tiny scenes, their goldens, and a real two-shard check of them (scene c fails: its
# golden is the image of another albedo).
mkdir -p scenes golden
for s in a:0.8 b:0.5 c:0.2; do
  echo "{\"image\": {\"width\": 8, \"height\": 8}, \"material\": {\"albedo\": [${s#*:}, 0.3, 0.3]},
    \"mesh\": {\"procedural\": \"sphere\", \"resolution_u\": 8, \"resolution_v\": 4}}" > "scenes/${s%%:*}.json"
done
"$glint" golden update --scenes scenes --golden golden >/dev/null || fail "golden update"
echo '{}' > golden/manifest.json
cp -r scenes scenes-c && sed -i 's/0.2, 0.3/0.25, 0.3/' scenes-c/c.json
cp -r scenes-c scenes2
for k in 1 2; do
  "$glint" golden check --scenes scenes-c --golden golden --shard $k/2 --report real >/dev/null
done
[ -f real/report-1-of-2.json ] && [ -f real/report-2-of-2.json ] || fail "no real parts"
expect 1 "^FAILED: 2 of 3 scenes passed, from 2 part" report merge real -o merged
grep -q '"complete": true' merged/report.json || fail "the real merge is not complete"
p1=real/report-1-of-2.json p2=real/report-2-of-2.json

# The issue's part of nothing, as written at e223b93.
mkdir -p nothing
echo '{"version": 1, "tool": "glint port check", "shard": {"index": 1, "count": 1}, "sharded": true,
  "selected": 0, "summary": {"scenes": 0, "failed": 0, "total_ms": 0}, "scenes": []}' > nothing/report-1-of-1.json
expect 2 "report-1-of-1.json: /version: a part of report version 1, not 2" report merge nothing
forge "$p1" empty/report-1-of-1.json 'j["run"]["selection"] = []; j["selected"] = 0; j["scenes"] = []; j["shard"] = {"index": 1, "count": 1}; j["summary"] = {"scenes": 0, "failed": 0, "total_ms": 0}'
expect 2 "report-1-of-1.json: /run/selection: empty: a check of no scene is never a pass" report merge empty
forge "$p1" zero/report-1-of-0.json 'j["shard"] = {"index": 1, "count": 0}'
expect 2 "report-1-of-0.json: /shard/count: must be an integer in \[1, 3\], got 0" report merge zero
forge "$p1" minus/report--1-of--1.json 'j["shard"] = {"index": -1, "count": -1}'
expect 2 "/shard/count: must be an integer in \[1, 3\], got -1" report merge minus
forge "$p1" huge/report-1-of-2.json 'j["shard"]["count"] = 2000000000'
expect 2 "/shard/count: must be an integer in \[1, 3\], got 2000000000" report merge huge
forge "$p1" wrongfile/report-2-of-2.json 'pass'
expect 2 "report-2-of-2.json: /shard: shard 1 of 2 in a file named report-2-of-2.json" report merge wrongfile

# Scenes against the selection: the failing scene renamed, one dropped, one added.
failing=$(python3 -c "import json; print([s['name'] for s in json.load(open('$p1'))['scenes'] + json.load(open('$p2'))['scenes'] if s['status'] != 'PASS'][0])")
[ "$failing" = c ] || fail "the failing scene is $failing, not c"
for p in "$p1" "$p2"; do grep -q '"name": "c"' "$p" && fp=$p; done
# Renamed with its links and bless hint, so that only the name gives it away.
forge "$fp" renamed/$(basename "$fp") 'j["scenes"] = [dict(s, name="c2", bless=s["bless"] + "2", files={k: (v.replace("c/", "c2/", 1) if k.endswith("_png") or k.endswith("_exr") else v) for k, v in s["files"].items()}) if s["name"] == "c" else s for s in j["scenes"]]'
expect 2 "/scenes/[0-9]/name: \"c2\" is not a scene of shard" report merge renamed
forge "$p1" dropped/report-1-of-2.json 'j["scenes"] = j["scenes"][1:]; j["summary"]["scenes"] -= 1'
expect 2 "/scenes: scene \"[ac]\" of this shard is missing" report merge dropped
forge "$p1" noprep/report-1-of-2.json 'del j["scenes"][0]["prepare_ms"]'
expect 2 "report-1-of-2.json: /scenes/0/prepare_ms: missing" report merge noprep
forge "$p1" badtime/report-1-of-2.json 'j["scenes"][0]["frame_ms"] = -1'
expect 2 "/scenes/0/frame_ms: must be a finite number" report merge badtime
forge "$p1" status/report-1-of-2.json 'j["scenes"][0]["status"] = "<img src=x onerror=alert(1)>"'
expect 2 "/scenes/0/status: \"<img src=x onerror=alert\(1\)>\" is not one of" report merge status
forge "$p1" link/report-1-of-2.json 'j["scenes"][0]["files"]["new_exr"] = "javascript:alert(2)"'
expect 2 "/scenes/0/files/new_exr: \"javascript:alert\(2\)\" is not this scene's" report merge link
forge "$p1" summary/report-1-of-2.json 'j["summary"]["failed"] = 0 if j["summary"]["failed"] else 1'
expect 2 "/summary/failed: does not count the part's" report merge summary
forge "$p1" unknown/report-1-of-2.json 'j["scenes"][0]["extra"] = 1'
expect 2 "/scenes/0/extra: unknown key" report merge unknown
forge merged/report.json remerge/report.json 'pass'
expect 2 "report.json: /merged: a merged report, not a part" report merge remerge -o remerge-out

# Deep parts: refused while reading, in bounded memory, no report written.
mkdir -p deep30k deep100k
python3 -c "print('{\"scenes\": ' + '[' * 30000 + ']' * 30000 + '}')" > deep30k/report-1-of-1.json
expect 2 "report-1-of-1.json: /scenes/0/0/.*nested deeper than 64" report merge deep30k
python3 -c "print('[' * 100000 + ']' * 100000)" > deep100k/report-1-of-1.json
expect 2 "nested deeper than 64" report merge deep100k
[ ! -e deep30k/report.json ] || fail "a refused merge wrote report.json"

# Two runs' shards: another scenes folder (golden check's candidate), another manifest.
"$glint" golden check --scenes scenes2 --golden golden --shard 2/2 --report other >/dev/null
mkdir -p mixed && cp real/report-1-of-2.json other/report-2-of-2.json mixed/
expect 1 "INCOMPLETE: .*report-2-of-2.json: a part of another run \(candidate scenes2, not scenes-c" report merge mixed
grep -q '"complete": false' mixed/report.json || fail "the mixed merge says complete"
cp -r golden golden2 && echo '{"comment": "another tier"}' > golden2/manifest.json
"$glint" golden check --scenes scenes-c --golden golden2 --shard 2/2 --report other2 >/dev/null
mkdir -p mixed2 && cp real/report-1-of-2.json other2/report-2-of-2.json mixed2/
expect 1 "INCOMPLETE: .*a part of another run \(golden tree sha256:" report merge mixed2
mkdir -p twice/a twice/b && cp "$p1" twice/a/ && cp "$p1" twice/b/
expect 1 "INCOMPLETE: .*report-1-of-2.json: shard 1 given twice" report merge twice/a twice/b -o twice
expect 1 "INCOMPLETE: shard 2 of 2 is missing" report merge twice/a

[ "$failures" -eq 0 ] || { echo "report_parts.sh: $failures case(s) failed" >&2; exit 1; }
echo "report_parts.sh: ok"
