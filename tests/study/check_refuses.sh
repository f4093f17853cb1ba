#!/usr/bin/env bash
# check_refuses.sh CHECK_PY DIR -- studies/error_vs_time/check.py must pass a well-formed study folder
# and fail (exit 1, naming the fault) on one with a NaN error, a missing configuration or a
# missing column. Each case is written into DIR/<case>/ (a manifest and one CSV).
set -u
check=$1 dir=$2
rm -rf "$dir"
fail=0
make_case() {  # make_case NAME CSV_TEXT
  mkdir -p "$dir/$1"
  cat > "$dir/$1/manifest.json" <<'JSON'
{"quick": true, "reps": 5, "parts": ["curvature"], "plots": [],
 "tables": {"t": {"part": "curvature", "columns": ["mesh", "factor", "error", "ms_median"],
                  "key": ["mesh", "factor"], "expected": [["torus", "2"], ["torus", "3"]]}}}
JSON
  printf '%s' "$2" > "$dir/$1/t.csv"
}
expect() {  # expect NAME CODE REGEX
  out=$(python3 "$check" "$dir/$1" 2>&1); rc=$?
  if [ "$rc" -ne "$2" ] || ! grep -qE -- "$3" <<<"$out"; then
    echo "check_refuses: case $1: exit $rc (wanted $2), output:"; echo "$out"; fail=1
  fi
}
make_case good $'mesh,factor,error,ms_median\ntorus,2,0.1,5\ntorus,3,0.05,7\n'
make_case nan $'mesh,factor,error,ms_median\ntorus,2,nan,5\ntorus,3,0.05,7\n'
make_case missing $'mesh,factor,error,ms_median\ntorus,2,0.1,5\n'
make_case column $'mesh,factor,error\ntorus,2,0.1\ntorus,3,0.05\n'
expect good 0 "ok$"
expect nan 1 "column error = nan is not finite"
expect missing 1 "configuration \{'mesh': 'torus', 'factor': '3'\} missing"
expect column 1 "header .* is not"
[ "$fail" = 0 ] && echo "check_refuses: 4 cases as expected"
exit "$fail"
