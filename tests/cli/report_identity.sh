#!/usr/bin/env bash
# report_identity.sh GLINT GOLDEN CANDIDATE SCRATCH -- a port check's report.json and JUnit
# name the glint that made them: `glint --version`'s first line is the JUnit's glint.version
# property, and report.json's "glint" holds its version and commit.
set -euo pipefail
glint=$1 golden=$2 candidate=$3 scratch=$4
fail() { echo "report_identity.sh: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
"$glint" port check --candidate "$candidate" --golden "$golden" --only sphere_phong \
  --report "$scratch/report" --junit "$scratch/junit.xml" >/dev/null
line=$("$glint" --version | head -n 1)
grep -qF "<property name=\"glint.version\" value=\"$line\"/>" "$scratch/junit.xml" ||
  fail "junit.xml lacks glint.version = $line"
python3 - "$scratch/report/report.json" "$line" <<'PY' || fail "report.json's glint"
import json, sys
g = json.load(open(sys.argv[1]))["glint"]
assert sys.argv[2].startswith("glint " + g["version"] + " (commit " + g["commit"]), g
assert "OpenEXR" in g["libraries"], g
PY
grep -q "glint: " "$scratch/report/index.html" || fail "the page does not name the glint"
echo "report_identity.sh: report.json, index.html and junit.xml name $line"
