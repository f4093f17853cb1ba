#!/usr/bin/env bash
# tests/port/render_candidate_refuses.sh SOURCE SCRATCH -- render_candidate.sh refuses, exit 2
# and deleting nothing, an output folder it did not make that holds anything (it used to
# `rm -rf` it without a word), and a path that is a file or a symlink; a folder it made itself
# (its marker file) is its own to empty. The refusals come before the port runs, so the
# port here is /bin/false (the OpenGL check then says SKIP: exit 77 where OUT is accepted).
set -u
src=$1 scratch=$2
script=$src/tests/port/render_candidate.sh
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
status=0
fail() { echo "render_candidate_refuses.sh: $*" >&2; status=1; }
mkdir -p "$scratch/mine" && echo precious >"$scratch/mine/notes.txt"
bash "$script" /bin/false "$src" "$scratch/mine" 2>"$scratch/mine.err"
rc=$?
[ $rc -eq 2 ] || fail "a folder holding notes.txt: exit $rc, wanted 2"
grep -q "a folder this script did not make" "$scratch/mine.err" || fail "message: $(cat "$scratch/mine.err")"
[ "$(cat "$scratch/mine/notes.txt" 2>/dev/null)" = precious ] || fail "notes.txt was deleted"
echo x >"$scratch/file"
bash "$script" /bin/false "$src" "$scratch/file" 2>/dev/null
[ $? -eq 2 ] || fail "a file as OUT: not refused"
ln -s "$scratch/mine" "$scratch/link"
bash "$script" /bin/false "$src" "$scratch/link" 2>/dev/null
[ $? -eq 2 ] || fail "a symlink as OUT: not refused"
# Accepted: a new folder, an empty one, one with the marker (/bin/false then fails the
# OpenGL check: 77, after the refusal checks).
mkdir -p "$scratch/empty" "$scratch/ours"
echo made >"$scratch/ours/.glint-candidate"
for ok in new empty ours; do
  bash "$script" /bin/false "$src" "$scratch/$ok" 2>/dev/null
  rc=$?
  [ $rc -eq 77 ] || fail "$ok: exit $rc, wanted 77 (accepted, then no OpenGL)"
done
[ $status -eq 0 ] && echo "ok: render_candidate.sh refuses folders it did not make"
exit $status
