#!/usr/bin/env bash
# default_budget.sh GLINT SCENE OUT: the default memory budget (3/4 of the machine's memory or
# of the cgroup's limit) refuses the largest run glint accepts (16384 x 16384 with four AOVs
# and 64 threads, about 22.4 GiB). On a machine whose default budget is larger, that run would
# be allowed and the refusal cannot be shown: the test is skipped (exit 77) and says why,
# rather than rendering 22 GiB.
set -u
export SOURCE=${SOURCE:-}
glint=$1 scene=$2 out=$3
need=$((224 * (1 << 30) / 10))
total=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) * 1024))
if [ -r /sys/fs/cgroup/memory.max ]; then
  limit=$(cat /sys/fs/cgroup/memory.max)
  [ "$limit" != max ] && [ "$limit" -lt "$total" ] && total=$limit
fi
budget=$((total / 4 * 3))
if [ "$budget" -ge "$need" ]; then
  echo "default_budget.sh: skipped: this machine's default budget ($budget bytes) exceeds the largest run glint accepts ($need bytes)"
  exit 77
fi
exec bash "$(dirname "$0")/expect.sh" 2 "over the memory budget of .* \\(3/4 of this machine's memory" \
  "$glint" render "$scene" -o "$out" --size 16384x16384 --aov Z,N,mask,highlight --threads 64
