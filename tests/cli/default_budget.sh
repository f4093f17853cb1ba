#!/usr/bin/env bash
# default_budget.sh GLINT SCENE OUT: the default memory budget (3/4 of the lowest of the
# machine's memory, the cgroup's limit and RLIMIT_AS: core/memory_budget.h) refuses a run that
# needs more than it: a 4096 x 4096 sphere with highlights (16.8 million vertices: curvature
# and all) at 16384 x 16384 with four AOVs, about 27 GiB. What the run needs is glint's own
# figure (the refusal under a tiny --max-memory); on a machine whose default budget is larger,
# the run would be allowed and the refusal cannot be shown: the test is skipped (exit 77) and
# says why, rather than rendering it.
set -u
export SOURCE=${SOURCE:-}
glint=$1 scene=$2 out=$3
big=$(dirname "$out")/default_budget_scene.json
mkdir -p "$(dirname "$out")"
echo '{"mesh": {"procedural": "sphere", "resolution_u": 4096, "resolution_v": 4096}, "highlights": {}}' > "$big"
args=(render "$big" -o "$out" --size 16384x16384 --aov Z,N,mask,highlight --threads 64)
need=$("$glint" "${args[@]}" --max-memory 64K 2>&1 | sed -n 's/.*needs about .* (\([0-9]*\) bytes; image.*/\1/p')
[ -n "$need" ] || { echo "default_budget.sh: no estimate from glint" >&2; exit 1; }
total=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) * 1024))
for f in /sys/fs/cgroup/memory.max /sys/fs/cgroup/memory/memory.limit_in_bytes; do
  [ -r "$f" ] || continue
  limit=$(cat "$f")
  [ "$limit" != max ] && [ "$limit" -lt "$total" ] && total=$limit
done
as=$(ulimit -v)
[ "$as" != unlimited ] && [ $((as * 1024)) -lt "$total" ] && total=$((as * 1024))
budget=$((total / 4 * 3))
if [ "$budget" -ge "$need" ]; then
  echo "default_budget.sh: skipped: this machine's default budget ($budget bytes) exceeds the run's need ($need bytes)"
  exit 77
fi
exec bash "$(dirname "$0")/expect.sh" 2 "over the memory budget of .* \\(3/4 of " "$glint" "${args[@]}"
