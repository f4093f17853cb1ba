#!/usr/bin/env bash
# tests/port/expect_fault.sh GLINT GLINT_GL_FAULT SOURCE OUT NAME... -- renders the NAMEd
# golden scenes with a fault build of the port and requires `glint port check` to FAIL them
# (exit 1): a port bug the goldens must catch. Passes (exit 0) only then; 77 (skipped) when
# no OpenGL context can be opened; 1 when the check passes the faulty port or errs otherwise.
set -u
glint=$1 gl=$2 src=$3 out=$4
shift 4
bash "$src/tests/port/render_candidate.sh" "$gl" "$src" "$out" "$@"
rc=$?
[ $rc -eq 77 ] && exit 77
[ $rc -eq 0 ] || { echo "the fault build failed to render" >&2; exit 1; }
only=()
for n in "$@"; do only+=(--only "$n"); done
"$glint" port check --candidate "$out" --golden "$src/golden" "${only[@]}"
rc=$?
if [ $rc -eq 1 ]; then
  echo "ok: glint port check fails $(basename "$gl") (exit 1)"
  exit 0
fi
echo "NOT CAUGHT: glint port check exited $rc on $(basename "$gl")" >&2
exit 1
