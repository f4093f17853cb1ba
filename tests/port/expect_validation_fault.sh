#!/usr/bin/env bash
# tests/port/expect_validation_fault.sh PORT SOURCE OUT NAME... -- renders the NAMEd golden
# scenes with a fault build of a port that runs under the Vulkan validation layer (glint-vk)
# and requires every render to FAIL on a validation message: "Vulkan validation" on its
# stderr and no image written (the run's outputs are committed only after the device closed
# cleanly). A port bug that the images cannot show (lavapipe runs a command buffer in order,
# so a missing barrier changes no pixel) and the layer must catch. Passes (exit 0) only then;
# 77 (skipped) when the port cannot open its device; 1 when a render succeeds, writes an
# image or fails for another reason.
set -u
port=$1 src=$2 out=$3
shift 3
bash "$src/tests/port/render_candidate.sh" "$port" "$src" "$out" "$@"
rc=$?
[ $rc -eq 77 ] && exit 77
status=0
for n in "$@"; do
  message=$(grep -o 'Vulkan validation [a-z]* \[[^]]*\]' "$out/$n/stderr.txt" | head -n 1)
  if [ -n "$message" ] && [ ! -e "$out/$n/image.exr" ]; then
    echo "ok: $n: $(basename "$port") fails on $message"
  else
    echo "NOT CAUGHT: $n: $([ -e "$out/$n/image.exr" ] && echo "an image written" || echo "no image"), stderr: $(tail -n 1 "$out/$n/stderr.txt")" >&2
    status=1
  fi
done
[ $rc -eq 1 ] || status=1  # render_candidate.sh says whether any render failed
exit $status
