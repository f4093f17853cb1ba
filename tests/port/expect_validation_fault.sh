#!/usr/bin/env bash
# tests/port/expect_validation_fault.sh PORT SOURCE OUT NAME... -- renders the NAMEd golden
# scenes with a fault build of a port that runs under the Vulkan validation layer (glint-vk,
# validation on by default) and requires every render to FAIL on a validation message: exit
# 1, "Vulkan validation" on stderr, no image written. A port bug that the images cannot show
# (lavapipe runs a command buffer in order, so a missing barrier changes no pixel) and the
# layer must catch. Passes (exit 0) only then; 77 (skipped) when the port cannot open its
# device; 1 when a render succeeds, writes an image or fails for another reason.
set -u
port=$1 src=$2 out=$3
shift 3
if ! reason=$("$port" info 2>&1); then
  echo "SKIP: $(basename "$port") cannot open its device here: $reason" >&2
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
status=0
for n in "$@"; do
  "$port" "$src/scenes/$n.json" -o "$out/$n.exr" 2>"$out/$n.stderr"
  rc=$?
  message=$(grep -o 'Vulkan validation [a-z]* \[[^]]*\]' "$out/$n.stderr" | head -n 1)
  if [ $rc -eq 1 ] && [ -n "$message" ] && [ ! -e "$out/$n.exr" ]; then
    echo "ok: $n: $(basename "$port") fails on $message"
  else
    echo "NOT CAUGHT: $n: exit $rc, $([ -e "$out/$n.exr" ] && echo "an image written" || echo "no image"), stderr: $(tail -n 1 "$out/$n.stderr")" >&2
    status=1
  fi
done
exit $status
