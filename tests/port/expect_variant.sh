#!/usr/bin/env bash
# tests/port/expect_variant.sh GLINT GLINT_GL_VARIANT SOURCE CORRECT OUT NAME... [--false-fail
# NAME...] -- a correct-port variant (a build that computes as real GPUs may within their
# specs: ports/gl/shaders.h) rendered on the NAMEd golden scenes. Requires:
#  - `glint port check` to PASS, without a WARN, every scene named before --false-fail;
#  - to FAIL every scene named after it: the tier's known false FAILs of a correct port
#    (docs/porting.md, "Margins"; issue 24's check change is what will clear them, and then
#    this test fails until the scene moves before --false-fail);
#  - the variant to be one: some scene's image.exr differs, byte for byte, from the correct
#    port's in CORRECT (the "port: render" candidate), so a variant that changed nothing
#    cannot pass.
# 77 (skipped) when no OpenGL context can be opened.
set -u
glint=$1 gl=$2 src=$3 correct=$4 out=$5
shift 5
pass=() false_fail=()
while [ $# -gt 0 ] && [ "$1" != "--false-fail" ]; do pass+=("$1"); shift; done
[ $# -gt 0 ] && { shift; false_fail=("$@"); }
all=("${pass[@]}" "${false_fail[@]}")
source "$src/tests/port/render_scenes.sh"
render_scenes variant "$gl" "$src" "$out" "${all[@]}"
log=$("$glint" port check --candidate "$out" --golden "$src/golden" "${only[@]}")
rc=$?
echo "$log"
[ $rc -le 1 ] || { echo "glint port check erred (exit $rc)" >&2; exit 1; }
for n in "${pass[@]}"; do
  grep -q "^PASS $n " <<<"$log" ||
    { echo "NOT PASSED: $n (a correct port must PASS, without a WARN)" >&2; exit 1; }
done
for n in "${false_fail[@]}"; do
  grep -q "^FAIL $n " <<<"$log" ||
    { echo "$n no longer FAILs $(basename "$gl"): move it before --false-fail" >&2; exit 1; }
done
for n in "${all[@]}"; do
  if ! cmp -s "$out/$n/image.exr" "$correct/$n/image.exr"; then
    echo "ok: $(basename "$gl") draws $n differently from the correct port; verdicts as required"
    exit 0
  fi
done
echo "NOT A VARIANT: $(basename "$gl") draws every scene as the correct port does" >&2
exit 1
