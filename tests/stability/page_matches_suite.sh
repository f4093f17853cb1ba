#!/usr/bin/env bash
# page_matches_suite.sh TEST_STABILITY PAGE: passes only when the page (docs/stability.md)
# and the suite name the same cases. A case of the page is a table row whose first cell is
# the case's name in backquotes, "| `geometry: ...` | ...": exactly the doctest name that
# `TEST_STABILITY --list-test-cases` prints. Each name must appear once on each side.
set -euo pipefail
bin=$1
page=$2
[[ -f $page ]] || { echo "page_matches_suite: $page: no such file" >&2; exit 1; }
suite=$("$bin" --list-test-cases --no-intro=true | grep -v -e '^\[doctest\]' -e '^=====' | sed '/^$/d' | sort)
listed=$(grep -o '^| `[^`]*`' "$page" | sed -e 's/^| `//' -e 's/`$//' | sort)
[[ -n $suite ]] || { echo "page_matches_suite: $bin lists no test case" >&2; exit 1; }
status=0
dups=$(printf '%s\n' "$listed" | uniq -d)
if [[ -n $dups ]]; then
  printf '%s: listed more than once: %s\n' "$page" "$dups" >&2
  status=1
fi
only_suite=$(comm -23 <(printf '%s\n' "$suite") <(printf '%s\n' "$listed" | uniq))
only_page=$(comm -13 <(printf '%s\n' "$suite") <(printf '%s\n' "$listed" | uniq))
if [[ -n $only_suite ]]; then
  printf '%s: case of the suite missing from the page: %s\n' "$page" "$only_suite" >&2
  status=1
fi
if [[ -n $only_page ]]; then
  printf '%s: case of the page missing from the suite: %s\n' "$page" "$only_page" >&2
  status=1
fi
[[ $status -eq 0 ]] && echo "page_matches_suite: $(printf '%s\n' "$suite" | wc -l) cases, the same on both sides"
exit $status
