#!/usr/bin/env bash
# expect.sh CODE REGEX PROGRAM ARGS... : run PROGRAM, require exit code CODE and output
# (stdout and stderr together) matching REGEX (grep -E). Arguments may use $SOURCE.
set -u
code=$1 regex=$2; shift 2
args=()
for a in "$@"; do args+=("${a//\$SOURCE/$SOURCE}"); done
out=$("${args[@]}" 2>&1); rc=$?
echo "$out"
if [ "$rc" -ne "$code" ]; then echo "expect.sh: exit code $rc, wanted $code" >&2; exit 1; fi
if ! grep -qE -- "$regex" <<<"$out"; then echo "expect.sh: output does not match /$regex/" >&2; exit 1; fi
exit 0
