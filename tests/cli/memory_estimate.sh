#!/usr/bin/env bash
# memory_estimate.sh GLINT SOURCE SCRATCH: the memory estimate a run is refused by
# (src/cli/memory_budget.h, glint/render/memory_estimate.h, core/json_file.h) is within 25 %
# of the peak resident set the run really takes, on each kind of input that grows it (issue
# 26's cases, at sizes a test suite can afford; `tools/memory_cases.sh` runs the issue's own):
#   the image (an RGBA frame at 1024 x 1024; every AOV at 4 x 4 samples), a procedural grid
#   mesh (sphere 1024 x 1024: 1 M vertices), the same with highlights (adjacency, curvature,
#   projectors: sphere 256 x 256), an icosphere (subdivisions 8), a mesh file (OFF, 262 k
#   vertices), a scene whose JSON holds 5 million values, and a port's projectors.json of
#   38 MB. The estimate is the figure glint states when it refuses the run (a budget below it:
#   render's "(N bytes; ...)", a document's "(N bytes: ...)" plus what the run holds).
# Label measures-memory: under ASan the resident set holds the shadow and the quarantine.
set -u
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
. "$(dirname "${BASH_SOURCE[0]}")/fail_counting.sh"
peak() { /usr/bin/time -f "%M" -o peak.txt "$@" >/dev/null 2>&1; tail -1 peak.txt; }
compare() {  # NAME ESTIMATE RSS_BYTES
  local ratio
  ratio=$(python3 -c "print(f'{$2 / $3:.3f}')")
  echo "$1: estimate $2 bytes, peak RSS $3 bytes, estimate / RSS $ratio"
  python3 -c "import sys; sys.exit(0 if abs($2 / $3 - 1) <= 0.25 else 1)" ||
    fail "$1: the estimate is not within 25 % of the peak RSS (ratio $ratio)"
}
render_case() {  # NAME SCENE ARGS...
  local name=$1 scene=$2; shift 2
  local out est rss
  out=$("$glint" render "$scene" -o m.exr "$@" --max-memory 64K 2>&1)
  est=$(sed -n 's/.*needs about .* (\([0-9]*\) bytes; image.*/\1/p' <<<"$out")
  [ -n "$est" ] || { fail "$name: no estimate in: $out"; return; }
  rss=$(( $(peak "$glint" render "$scene" -o m.exr --png m.png "$@") * 1024 ))
  compare "$name" "$est" "$rss"
}
document_case() {  # NAME BUDGET COMMAND...: the estimate is the refused document's need
  local name=$1 budget=$2; shift 2
  local out need held rss
  out=$("$@" --max-memory "$budget" 2>&1)
  need=$(sed -n 's/.*this document needs about .* in memory (\([0-9]*\) bytes:.*/\1/p' <<<"$out")
  held=$(sed -n 's/.*less the \([0-9]*\) bytes the run holds.*/\1/p' <<<"$out")
  [ -n "$need" ] || { fail "$name: no estimate in: $out"; return; }
  rss=$(( $(peak "$@") * 1024 ))
  compare "$name" $((need + ${held:-0})) "$rss"
}

echo '{"image": {"width": 64, "height": 48, "samples": 4}, "mesh": {"procedural": "sphere", "resolution_u": 16, "resolution_v": 8}}' > ss4.json
mesh() { echo "{\"image\": {\"width\": 64, \"height\": 64}, \"mesh\": $1${2:+, $2}}"; }
mesh '{"procedural": "sphere", "resolution_u": 1024, "resolution_v": 1024}' > grid.json
mesh '{"procedural": "sphere", "resolution_u": 256, "resolution_v": 256}' '"highlights": {}' > highlights.json
mesh '{"procedural": "icosphere", "subdivisions": 8}' > icosphere.json
python3 - <<'EOF'
import math
n = 512
V = [(math.sin(math.pi * j / n) * math.cos(2 * math.pi * i / n), math.cos(math.pi * j / n),
      math.sin(math.pi * j / n) * math.sin(2 * math.pi * i / n)) for j in range(1, n) for i in range(n)]
V += [(0, 1, 0), (0, -1, 0)]
at = lambda j, i: (j - 1) * n + i % n
F = [(len(V) - 2, at(1, i + 1), at(1, i)) for i in range(n)]
F += [(len(V) - 1, at(n - 1, i), at(n - 1, i + 1)) for i in range(n)]
for j in range(1, n - 1):
    for i in range(n):
        F += [(at(j, i), at(j, i + 1), at(j + 1, i + 1)), (at(j, i), at(j + 1, i + 1), at(j + 1, i))]
with open("sphere.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
    f.write("".join("%.9g %.9g %.9g\n" % v for v in V) + "".join("3 %d %d %d\n" % t for t in F))
# A scene whose JSON holds 5 million values (a comment is a string: the run then stops, exit 2,
# after the document was read).
open("big_scene.json", "w").write(
    '{"mesh": {"procedural": "sphere"}, "comment": [' + ",".join(["[]"] * 5000000) + "]}")
EOF
mesh '{"file": "sphere.off"}' > file.json

render_case "image, RGBA 1024x1024" "$src/tests/data/rotating_sphere.json" --size 1024x1024 --threads 2
render_case "image, every AOV at 4x4 samples" ss4.json --size 512x512 --aov Z,N,mask,highlight --threads 2
render_case "procedural sphere 1024x1024" grid.json --threads 2
render_case "sphere 256x256 with highlights" highlights.json --threads 2
render_case "icosphere, 8 subdivisions" icosphere.json --threads 2
render_case "OFF file, 262k vertices" file.json --threads 2
document_case "scene JSON of 5 million values" 16M "$glint" render big_scene.json -o m.exr

mkdir -p cand/table_knot
cp "$src/golden/table_knot/image.exr" cand/table_knot/
python3 - "$src/golden/table_knot/projectors.json" cand/table_knot/projectors.json <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
p = j["projectors"]
j["projectors"] = p * (28_000_000 // len(json.dumps(p)))  # 38 MB indented
open(sys.argv[2], "w").write(json.dumps(j, indent=1))
EOF
document_case "port check, 38 MB projectors.json" 64M \
  "$glint" port check --candidate cand --golden "$src/golden" --only table_knot

[ "$failures" -eq 0 ] || { echo "memory_estimate.sh: $failures case(s) failed" >&2; exit 1; }
echo "memory_estimate.sh: ok"
