#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS] -- fuzz glint's readers with libFuzzer (clang 14), all targets at
# once under nice, each for SECONDS (default 60), under -rss_limit_mb so that the memory
# bounds are fuzzed too.
#
# Targets (tests/fuzz/fuzz_targets.h): off, obj, ply (load_mesh), scene (parse_scene),
# image (read_image, as `glint diff` reads), and the JSON readers: compare_json (two documents,
# as `glint diff A.json B.json`), report_part (read_report_part, as `glint report merge`),
# manifest (load_manifest), projectors and curvature (a candidate's document as `glint port
# check` judges it). The build is build-fuzz/ (clang, GLINT_FUZZ=ON,
# ASan + UBSan). Each target starts from its seed corpus tests/fuzz/corpus/TARGET and its
# kept findings tests/fuzz/regressions/TARGET, grows a working corpus in
# build-fuzz/corpus/TARGET (never committed), and writes crashes, leaks, timeouts and
# out-of-memory inputs to build-fuzz/findings/TARGET/. Keep a fixed finding by copying it
# to tests/fuzz/regressions/TARGET/, which ctest replays ("fuzz: replay TARGET"). Fork mode
# (-fork=1, -ignore_*): a finding does not end the run, each target runs its whole time.
# Environment: FUZZ_TARGETS="off obj" to run a subset; FUZZ_RSS_MB (default 2048); FUZZ_NICE,
# the fuzzers' niceness (default 19; 15 gives them a fairer share of a machine others load).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
targets=${FUZZ_TARGETS:-off obj ply scene image compare_json report_part manifest projectors curvature}
rss=${FUZZ_RSS_MB:-2048}
niceness=${FUZZ_NICE:-19}
build="$root/build-fuzz"

# clang's libFuzzer and sanitizer runtimes (Debian: clang-14, libclang-rt-14-dev).
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "fuzz: missing ${missing[*]}; run: sudo apt-get install ${missing[*]}" >&2
    exit 2
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
"$root/tools/setup.sh" >/dev/null  # packages and meshes

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++-14 -DGLINT_FUZZ=ON -DGLINT_SANITIZE=ON >&2
fi
cmake --build "$build" --target $(for t in $targets; do printf 'fuzz_%s ' "$t"; done) >&2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
stamp="$build/logs/.started"  # findings newer than this are this run's
mkdir -p "$build/logs" && touch "$stamp"
pids=()
for t in $targets; do
  mkdir -p "$build/corpus/$t" "$build/findings/$t" "$build/logs"
  seeds=("$root/tests/fuzz/corpus/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && seeds+=("$root/tests/fuzz/regressions/$t")
  (cd "$build/findings/$t" &&
    nice -n "$niceness" "$build/fuzz/fuzz_$t" "$build/corpus/$t" "${seeds[@]}" \
      -max_total_time="$seconds" -rss_limit_mb="$rss" -timeout=10 -print_final_stats=1 \
      -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -artifact_prefix="$build/findings/$t/" >"$build/logs/$t.log" 2>&1) &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
# The summary from the fork-mode parent's last status line ("#RUNS: cov: C ft: F corp: N
# exec/s E ... time: Ts"), whose exec/s is the last job's: the rate given is RUNS / T.
for t in $targets; do
  log="$build/logs/$t.log"
  last=$(grep -E "^#[0-9]+: cov:" "$log" | tail -1 || true)
  read -r runs cov ft corp secs < <(sed -E 's/^#([0-9]+): cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+).* time: ([0-9]+)s.*/\1 \2 \3 \4 \5/' <<<"$last") || true
  rate=$([ -n "${secs:-}" ] && [ "$secs" -gt 0 ] && echo $((runs / secs)) || echo "?")
  found=$(find "$build/findings/$t" -type f -newer "$stamp" | wc -l)
  echo "fuzz $t: ${runs:-?} runs in ${secs:-?} s, $rate exec/s, cov ${cov:-?}, ft ${ft:-?}," \
    "corpus ${corp:-?}, findings: $found (build-fuzz/findings/$t)"
done
exit $status
