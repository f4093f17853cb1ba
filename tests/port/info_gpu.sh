#!/bin/bash
# `glint-gl info --gpu` on a machine with no hardware OpenGL device: exit 1 and one line that
# says why, naming no EGL error the refusal did not have (a software device is refused by
# glint, not by EGL; eglGetError after the teardown would report EGL_SUCCESS, 0x3000).
# Usage: info_gpu.sh GLINT_GL.  Exits 77 (skipped) where a hardware device exists.
set -u
err=$("$1" info --gpu 2>&1 >/dev/null)
rc=$?
if [ $rc -eq 0 ]; then echo "a hardware device is present: nothing to check"; exit 77; fi
echo "rc=$rc: $err"
[ $rc -eq 1 ] || { echo "FAIL: exit $rc, not 1"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
case "$err" in
  *"EGL error 0x3000"*) echo "FAIL: names EGL_SUCCESS as the error"; exit 1 ;;
  "glint-gl: no usable device: "*) exit 0 ;;
  *) echo "FAIL: not glint-gl's refusal"; exit 1 ;;
esac
