#!/usr/bin/env bash
# tools/port_flip_study.sh [--update] [OUT] -- FLIP against the per-pixel port tier, on every
# build of the GLSL port there is (docs/porting.md, "FLIP against the port tier").
#
# The builds, each rendering every golden scene as `port: render` does
# (tests/port/render_candidate.sh), then `glint port check` under the shipped port manifest,
# which reports FLIP's figures per scene:
#   correct        BUILD/glint-gl
#   variant NAME   BUILD/variants/glint-gl-NAME   (correct ports built another way; any there)
#   fault NAME     BUILD/faults/glint-gl-NAME     (port bugs the goldens must catch)
# tools/port_flip_study.py then says, from the reports, how well FLIP's mean and 95th
# percentile separate the faults from the correct builds, against the tier's verdicts.
# Prints the tables (markdown) on stdout; with --update, also rewrites the generated part of
# docs/porting.md. The candidates and reports stay in OUT (default out/port_flip_study).
# CANDIDATES=DIR takes each build's candidate from DIR/LABEL/candidate where there is one
# (tools/port_study.sh's out/port_study/margins: the same builds rendering the same scenes)
# instead of rendering it again; only the checks run.
# Needs an OpenGL 4.5 context (llvmpipe does); exit 77 when none opens. Progress on stderr.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
update=()
if [ "${1:-}" = "--update" ]; then
  update=(--update "$root/docs/porting.md")
  shift
fi
out=${1:-$root/out/port_flip_study}
mkdir -p "$out"

builds=("correct=$build/glint-gl")
for kind in variants faults; do
  for gl in "$build/$kind"/glint-gl-*; do
    [ -x "$gl" ] || continue
    name=${gl##*/glint-gl-}
    builds+=("${kind%s}:$name=$gl")
  done
done

manifest=$root/golden/port-manifest.json
for entry in "${builds[@]}"; do
  label=${entry%%=*} gl=${entry#*=}
  dir=$out/${label//:/-}
  echo "port_flip_study: $label ($gl)" >&2
  candidate=$dir/candidate
  set +e
  if [ -n "${CANDIDATES:-}" ] && [ -d "$CANDIDATES/${label//:/-}/candidate" ]; then
    candidate=$CANDIDATES/${label//:/-}/candidate
    echo "port_flip_study: $label: candidate taken from $candidate" >&2
    rc=0
  else
    bash "$root/tests/port/render_candidate.sh" "$gl" "$root" "$dir/candidate" 2>"$dir.render.log"
    rc=$?
  fi
  set -e
  if [ $rc -eq 77 ]; then
    cat "$dir.render.log" >&2
    exit 77
  fi
  [ $rc -eq 0 ] || { echo "port_flip_study: $label failed to render (see $dir.render.log)" >&2; exit 1; }
  # The check fails the faults (exit 1): that is the measurement, not an error.
  "$build/glint" port check --candidate "$candidate" --golden "$root/golden" \
    --manifest "$manifest" --report "$dir/report" >"$dir.check.txt" || true
  [ -f "$dir/report/report.json" ] || { echo "port_flip_study: no report for $label" >&2; exit 1; }
done

# The port tier's own cases (tests/golden/port_cases_test.cpp: images derived from the
# goldens, each a candidate folder holding table_knot), checked the same way.
cases=()
if [ -x "$build/tests/test_golden" ]; then
  echo "port_flip_study: the port tier's cases" >&2
  "$build/tests/test_golden" "--test-case=port tier:*" >"$out/cases.log" 2>&1 || true
  for d in "$build"/test-scratch/port-cases/*/; do
    name=$(basename "$d")
    # flip-*: the FLIP test's own copies of the golden and of lost-103.
    [ -f "$d/table_knot/image.exr" ] && [ "${name#flip-}" = "$name" ] || continue
    mkdir -p "$out/case-$name"
    "$build/glint" port check --candidate "$d" --golden "$root/golden" --manifest "$manifest" \
      --only table_knot --report "$out/case-$name/report" >"$out/case-$name.check.txt" || true
    cases+=("case:$name")
  done
fi

python3 "$root/tools/port_flip_study.py" "${update[@]}" "$out" "${builds[@]%%=*}" "${cases[@]}"
