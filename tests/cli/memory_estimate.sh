#!/usr/bin/env bash
# memory_estimate.sh GLINT DATA SCRATCH: the memory estimate glint refuses runs by
# (src/cli/memory_budget.h) must bound what a run really takes: the peak resident set of
# renders on both sinks (an RGBA frame's tiles copied; every AOV at 4x4 samples, resolved
# tile group by tile group) stays under the estimate the refusal message states.
set -u
glint=$1 data=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
echo '{"image": {"width": 64, "height": 48, "samples": 4}, "mesh": {"procedural": "sphere", "resolution_u": 16, "resolution_v": 8}}' > "$dir/ss4.json"
check() {  # SCENE ARGS...
  local scene=$1; shift
  est=$("$glint" render "$scene" -o "$dir/m.exr" "$@" --max-memory 1K 2>&1 | sed -n 's/.*(\([0-9]*\) bytes;.*/\1/p')
  [ -n "$est" ] || { echo "no estimate in the refusal" >&2; exit 1; }
  rss_kib=$( { /usr/bin/time -f "%M" "$glint" render "$scene" -o "$dir/m.exr" --png "$dir/m.png" "$@" >/dev/null; } 2>&1 | tail -1)
  echo "$scene $*: estimate $est bytes, peak RSS $((rss_kib * 1024)) bytes"
  [ $((rss_kib * 1024)) -le "$est" ] || { echo "peak RSS over the estimate" >&2; exit 1; }
}
check "$data/rotating_sphere.json" --size 1024x1024 --threads 2
check "$dir/ss4.json" --size 512x512 --aov Z,N,mask,highlight --threads 2
echo ok
