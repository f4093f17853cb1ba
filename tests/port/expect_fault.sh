#!/usr/bin/env bash
# tests/port/expect_fault.sh [--each] GLINT GLINT_GL_FAULT SOURCE OUT NAME... -- renders the
# NAMEd golden scenes with a fault build of the port and requires `glint port check` to FAIL
# them (exit 1; with --each, every NAMEd scene's line FAIL): a port bug the goldens must
# catch. Passes (exit 0) only then; 77 (skipped) when no OpenGL context can be opened; 1 when
# the check passes the faulty port (or, with --each, one of the scenes) or errs otherwise.
set -u
each=0
[ "$1" = "--each" ] && { each=1; shift; }
glint=$1 gl=$2 src=$3 out=$4
shift 4
source "$src/tests/port/render_scenes.sh"
render_scenes "fault build" "$gl" "$src" "$out" "$@"
"$glint" port check --candidate "$out" --golden "$src/golden" "${only[@]}" | tee "$out.check.txt"
rc=${PIPESTATUS[0]}
if [ $rc -eq 1 ] && [ $each -eq 1 ]; then
  for n in "$@"; do
    grep -q "^FAIL $n\b" "$out.check.txt" ||
      { echo "NOT CAUGHT on $n: $(basename "$gl") (every named scene must FAIL)" >&2; exit 1; }
  done
fi
if [ $rc -eq 1 ]; then
  echo "ok: glint port check fails $(basename "$gl") (exit 1)"
  exit 0
fi
echo "NOT CAUGHT: glint port check exited $rc on $(basename "$gl")" >&2
exit 1
