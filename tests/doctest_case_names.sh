#!/bin/bash
# Usage: doctest_case_names.sh PROGRAM...
# Fails when a doctest case name holds ';': doctest_discover_tests keeps names in a CMake
# list, so such a case's ctest test filters on part of its name, runs no case and passes.
set -u
status=0
for program in "$@"; do
  if ! names=$("$program" --list-test-cases --no-version 2>&1); then
    echo "$program --list-test-cases failed: $names" >&2
    status=1
    continue
  fi
  while IFS= read -r name; do
    echo "$(basename "$program"): case \"$name\" holds ';' (ctest runs nothing for it)" >&2
    status=1
  done < <(grep -F ';' <<<"$names")
done
[ $status -eq 0 ] && echo "$# programs, no case name holds ';'"
exit $status
