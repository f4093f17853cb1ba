#!/usr/bin/env bash
# tests/cli/readme_port.sh SOURCE BUILD SCRATCH -- the README's "Checking a port" commands,
# as written there, run from a folder laid out like the source tree (build/, golden/, scenes/
# and tests/ linked to the real ones), on one scene (the commands' own NAME and --only
# arguments appended, so that this stays quick): the GLSL port renders a candidate, `port
# check` passes it and writes the report and the JUnit file. And the README's GPU row words:
# not measured on a GPU yet, nothing about where this was built. Exit 77 when the port
# cannot open OpenGL here.
set -u
src=$1 build=$2 scratch=$3
readme=$src/README.md
status=0
fail() { echo "readme_port.sh: $*" >&2; status=1; }
block=$(awk '/^### Checking a port/{on=1; next} /^#/{on=0} on && /^    [^ ]/' "$readme")
render=$(grep -m1 'tests/port/render_candidate.sh' <<<"$block" | sed 's/ *#.*//; s/^    //')
check=$(grep -m1 'glint port check' <<<"$block" | sed 's/ *#.*//; s/^    //')
[ -n "$render" ] || fail "the README's quick start has no render_candidate.sh command"
[ -n "$check" ] || fail "the README's quick start has no glint port check command"
flat=$(tr '\n' ' ' <"$readme" | tr -s ' ')
grep -q "has not been measured on a GPU yet" <<<"$flat" || fail "README: the GPU row's words"
grep -qi "task had no GPU\|no GPU machine" <<<"$flat" && fail "README: words about where it was built"
[ $status -eq 0 ] || exit 1
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
for d in golden scenes tests; do ln -s "$src/$d" "$scratch/$d"; done
ln -s "$build" "$scratch/build"
cd "$scratch" || exit 1
echo "+ $render table_knot"
bash -c "$render table_knot"
rc=$?
[ $rc -eq 77 ] && { echo "SKIP: no OpenGL here"; exit 77; }
[ $rc -eq 0 ] || fail "the render command exited $rc"
echo "+ $check --only table_knot"
out=$(bash -c "$check --only table_knot" 2>&1)
rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "the check command exited $rc"
grep -q "^PASS table_knot" <<<"$out" || fail "table_knot did not PASS"
[ -f port-report/index.html ] || fail "no report page"
[ -f port-report/junit.xml ] || fail "no JUnit file"
[ $status -eq 0 ] && echo "ok: the README's port commands pass"
exit $status
