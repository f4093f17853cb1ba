#!/usr/bin/env bash
# port_verdicts.sh GLINT SOURCE SCRATCH -- verdicts of `glint port check` that were wrong
# (issue 24), each with the exit code, the line and, where one is written, the JUnit case and
# the report:
#  - a candidate scene with its documents but no image.exr is MISSING (exit 1), naming the
#    files it gave (it PASSED: the image is the main output);
#  - a candidate file that is a golden file (a symlink to golden/NAME/image.exr, a scene
#    folder linked to golden/NAME, a hard link, the golden folder itself or a folder inside
#    it) is refused before anything is compared, exit 2, naming the file (it PASSED with max
#    error 0);
#  - the report's summary table says why each scene failed (a reason column) and, in a port
#    check, shows no render time;
#  - run where golden/ is not, the message says where golden/ was looked up and --golden DIR
#    (and golden check's, where scenes/ is not, --scenes DIR).
set -u
glint=$1 src=$2 scratch=$3
golden=$src/golden
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
status=0
fail() { echo "port_verdicts.sh: $*" >&2; status=1; }
# expect CASE CODE REGEX ARGS...: glint ARGS exits CODE, its output matching REGEX.
expect() {
  local name=$1 code=$2 regex=$3
  shift 3
  "$glint" "$@" >"$scratch/$name.txt" 2>&1
  local rc=$?
  [ $rc -eq "$code" ] || fail "$name: exit $rc, wanted $code: $(tail -n 3 "$scratch/$name.txt")"
  grep -qE -- "$regex" "$scratch/$name.txt" || fail "$name: output lacks /$regex/: $(cat "$scratch/$name.txt")"
}

# The documents without the image.
c=$scratch/no-image
mkdir -p "$c/table_knot"
cp "$golden/table_knot/projectors.json" "$golden/table_knot/curvature.json" "$c/table_knot/"
expect no-image 1 "^MISSING table_knot \[image.exr not provided, projectors.json computed by the port, curvature.json computed by the port\]: .*table_knot/image.exr not provided \(the image is the main output; given: projectors.json, curvature.json\)" \
  port check --candidate "$c" --golden "$golden" --only table_knot --junit "$scratch/no-image.xml" \
  --report "$scratch/no-image-report"
grep -q '<failure type="MISSING" message="[^"]*given: projectors.json, curvature.json' \
  "$scratch/no-image.xml" || fail "no-image: the JUnit case is not a MISSING failure naming the files given"
grep -q '"status": "MISSING"' "$scratch/no-image-report/report.json" || fail "no-image: report status"
grep -q 'given: projectors.json, curvature.json' "$scratch/no-image-report/index.html" ||
  fail "no-image: the report page does not name the files given"
grep -q '^FAILED: 0 of 1 scenes passed' "$scratch/no-image.txt" || fail "no-image: summary"

# The report's summary table: a reason per scene (what failed), no render time (a port check
# renders nothing). table_knot given sphere_phong's image and table_sphere's projectors.
c=$scratch/wrong
mkdir -p "$c/table_knot"
cp "$golden/sphere_phong/image.exr" "$c/table_knot/"
cp "$golden/table_sphere/projectors.json" "$c/table_knot/"
expect wrong 1 "^FAIL table_knot" port check --candidate "$c" --golden "$golden" --only table_knot \
  --report "$scratch/wrong-report"
page=$scratch/wrong-report/index.html
grep -q '<th>status</th><th>reason</th>' "$page" || fail "wrong: no reason column"
grep -q 'render ms\|render time' "$page" && fail "wrong: a port check's report shows a render time"
grep -q '<td>count, cluster, coverage, projectors.json seeds, projectors.json /projectors</td>' "$page" ||
  fail "wrong: the reason cell: $(grep -o '<td>count[^<]*</td>' "$page")"
grep -q '<td>missing image.exr</td>' "$scratch/no-image-report/index.html" ||
  fail "no-image: the reason cell"
# golden check's report keeps its render times (it renders).
expect golden-report 0 "^PASS sphere_phong" golden check --scenes "$src/scenes" --golden "$golden" \
  --only sphere_phong --report "$scratch/golden-report"
grep -q '<th>reason</th><th>render ms</th>' "$scratch/golden-report/index.html" ||
  fail "golden-report: no reason or render ms column"

# Golden files as candidate files.
c=$scratch/file-link
mkdir -p "$c/table_knot" && ln -s "$golden/table_knot/image.exr" "$c/table_knot/image.exr"
expect file-link 2 "file-link/table_knot/image.exr: resolves to .*golden/table_knot/image.exr, inside the golden folder" \
  port check --candidate "$c" --golden "$golden"
c=$scratch/folder-link
mkdir -p "$c" && ln -s "$golden/table_knot" "$c/table_knot"
expect folder-link 2 "folder-link/table_knot/image.exr: resolves to .*golden/table_knot/image.exr" \
  port check --candidate "$c" --golden "$golden" --only table_knot
c=$scratch/hard-link
mkdir -p "$c/sphere_phong"
if ln "$golden/sphere_phong/image.exr" "$c/sphere_phong/image.exr" 2>/dev/null; then
  expect hard-link 2 "hard-link/sphere_phong/image.exr: is the same file as .*golden/sphere_phong/image.exr \(a hard link\)" \
    port check --candidate "$c" --golden "$golden"
else
  echo "note: no hard link from $scratch into $golden (another file system): that case not run"
fi
expect golden-itself 2 "is the golden folder: a port check compares a port's outputs with the goldens" \
  port check --candidate "$golden" --golden "$golden"
expect inside-golden 2 "resolves to .*golden/table_knot, inside the golden folder" \
  port check --candidate "$golden/table_knot" --golden "$golden"
ln -s "$golden" "$scratch/golden-link"
expect golden-link 2 "golden-link: is the golden folder" \
  port check --candidate "$scratch/golden-link" --golden "$golden"
# A real copy is a candidate like any other (glint's own dump is one): it passes.
c=$scratch/copy
mkdir -p "$c/sphere_phong" && cp "$golden/sphere_phong/image.exr" "$c/sphere_phong/"
expect copy 0 "^PASS sphere_phong" port check --candidate "$c" --golden "$golden" --only sphere_phong

# Run from another folder: where golden/ was looked up, and how to name it.
mkdir -p "$scratch/elsewhere"
(cd "$scratch/elsewhere" && "$glint" port check --candidate "$c" >"$scratch/elsewhere.txt" 2>&1)
rc=$?
[ $rc -eq 2 ] || fail "elsewhere: exit $rc, wanted 2"
grep -q "golden: no such golden folder in the working folder .*elsewhere (golden/ is looked up in the working folder; name another with --golden DIR)" \
  "$scratch/elsewhere.txt" || fail "elsewhere: $(cat "$scratch/elsewhere.txt")"
# golden check likewise, for scenes/.
(cd "$scratch/elsewhere" && "$glint" golden check >"$scratch/elsewhere-golden.txt" 2>&1)
rc=$?
[ $rc -eq 2 ] || fail "elsewhere-golden: exit $rc, wanted 2"
grep -q "scenes: no such scene folder in the working folder .*elsewhere (scenes/ is looked up in the working folder; name another with --scenes DIR)" \
  "$scratch/elsewhere-golden.txt" || fail "elsewhere-golden: $(cat "$scratch/elsewhere-golden.txt")"
[ $status -eq 0 ] && echo "ok: every verdict as it should be"
exit $status
