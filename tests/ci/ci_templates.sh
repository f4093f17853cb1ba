#!/usr/bin/env bash
# tests/ci/ci_templates.sh ENGINE FILE BUILD SOURCE SCRATCH -- the CI template FILE
# (docs/ci/) run on this machine by tests/ci/run_ci.py as ENGINE would run it, N = 3 shards:
# every job must succeed, the merged report must be complete and passed, and the merge rerun
# without shard 2's part must fail as INCOMPLETE. The glint package the jobs install is the
# one the fixture made from BUILD (SCRATCH/../ci-package/glint.deb: "a released package").
set -euo pipefail
engine=$1 file=$2 build=$3 src=$4 scratch=$5
fail() { echo "ci_templates.sh: $*" >&2; exit 1; }
package=$(cd "$build/test-scratch/ci-package" && pwd)
[ -f "$package/glint.deb" ] || fail "no $package/glint.deb (the fixture 'ci: the package the CI jobs install')"
extra=()
if [ "$engine" = kubernetes ]; then
  # The image of docs/ci/Dockerfile: glint installed, the goldens, scenes and CI scripts in
  # /opt/glint.
  image=$scratch-image
  rm -rf "$image" && mkdir -p "$image/docs"
  cp -r "$src/golden" "$src/scenes" "$image/"
  cp -r "$src/docs/ci" "$image/docs/"
  extra=(--image-path "/opt/glint=$image" --image-bin "$package/root/usr/bin")
fi
# This machine's temporary folder for the run, which must be empty after it: a job's own
# temporary files belong to its runner or pod (run_ci.py), as on the real engines.
export TMPDIR=$scratch-tmp
rm -rf "$TMPDIR" && mkdir -p "$TMPDIR"
out=$(python3 "$src/tests/ci/run_ci.py" "$engine" "$file" --source "$src" --work "$scratch" \
        --var "GLINT_DEB_URL=file://$package/glint.deb" --lost 2 "${extra[@]}") || {
  echo "$out"
  for l in "$scratch"/*.log; do echo "== $l"; tail -20 "$l"; done
  fail "the $engine pipeline did not run as it must"
}
echo "$out"
report=$(sed -n 's/^merged report: //p' <<<"$out")
python3 - "$report" <<'PY' || fail "the merged report is not complete and passed"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["complete"] is True, r["problems"]
assert r["summary"]["failed"] == 0, r["summary"]
assert r["parts"] == 3, r["parts"]
assert r["summary"]["scenes"] == r["selected"], (r["summary"], r["selected"])
PY
left=$(ls -A "$TMPDIR")
[ -z "$left" ] || fail "the $engine run left files in this machine's temporary folder: $left"
echo "ci_templates.sh: $engine ran $(basename "$file"): 3 shards merged into a complete report"
