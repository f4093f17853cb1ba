#!/usr/bin/env bash
# thread_limits.sh GLINT SOURCE SCRATCH: a thread that cannot start is never a hang (issue
# 26). The pool keeps the threads that started and the command says so on one warning line;
# the output is the same as with every thread. At e223b93 each of these hung at 0 % CPU:
#  - `prlimit --nproc=20` as an unprivileged user (here nobody, through setpriv, when run as
#    root) with --threads 64;
#  - `prlimit --as=1500000000` with --threads 256 (no address space for 256 stacks);
#  - `glint curvature procedural:sphere --threads 1024` under 4 GB of address space.
# Under the sanitizers (GLINT_SANITIZE=1) the address-space cases cannot run (ASan reserves
# terabytes of it) and are skipped, said on stdout.
set -u
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir" && chmod 1777 "$dir"
cd "$dir" || exit 1
. "$(dirname "${BASH_SOURCE[0]}")/fail_counting.sh"
tiny=$src/tests/data/tiny.json
"$glint" render "$tiny" -o all.exr --threads 2 || fail "the reference render"
check() {  # NAME OUTPUT COMMAND...: runs within 60 s, exit 0, warns, same image
  local name=$1 output=$2; shift 2
  out=$(timeout 60 "$@" 2>&1); rc=$?
  echo "$name: exit $rc: $(grep -m1 warning <<<"$out")"
  if [ "$rc" -ne 0 ]; then fail "$name: exit $rc, wanted 0: $out"; return; fi
  grep -qE "warning: started [0-9]+ of [0-9]+ threads \(.*\); running on [0-9]+, the output is the same" <<<"$out" ||
    fail "$name: no warning line: $out"
  [ -z "$output" ] || cmp -s "$output" all.exr || fail "$name: another image than with 2 threads"
}
if [ "$(id -u)" -eq 0 ]; then
  check "nproc 20, 64 threads" nproc.exr setpriv --reuid=nobody --regid=nogroup --clear-groups \
    prlimit --nproc=20 "$glint" render "$tiny" -o nproc.exr --threads 64
else
  check "nproc 20, 64 threads" nproc.exr prlimit --nproc=20 "$glint" render "$tiny" -o nproc.exr --threads 64
fi
if [ -n "${GLINT_SANITIZE:-}" ]; then
  echo "thread_limits.sh: address-space cases skipped under the sanitizers"
else
  check "1.5 GB of address space, 256 threads" as.exr \
    prlimit --as=1500000000 "$glint" render "$tiny" -o as.exr --threads 256
  check "4 GB of address space, curvature on 1024 threads" "" \
    prlimit --as=4000000000 "$glint" curvature procedural:sphere --threads 1024
fi
[ "$failures" -eq 0 ] || { echo "thread_limits.sh: $failures case(s) failed" >&2; exit 1; }
echo "thread_limits.sh: ok"
