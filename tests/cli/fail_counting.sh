# tests/cli/fail_counting.sh -- sourced by the tests/cli scripts that run many cases:
# `fail MESSAGE` says "SCRIPT: FAILED: MESSAGE" on stderr and exits 1, or, with KEEP_GOING=1
# (for before/after tables), counts the failure in $failures and goes on.
failures=0
fail() {
  echo "$(basename "$0"): FAILED: $*" >&2
  failures=$((failures + 1))
  [ -n "${KEEP_GOING:-}" ] || exit 1
}
