# tests/port/render_scenes.sh -- sourced by expect_fault.sh and expect_variant.sh:
# render_scenes WHAT GL SRC OUT NAME... renders the NAMEd golden scenes with the port GL into
# the candidate folder OUT (render_candidate.sh) and sets `only` to the matching `--only NAME`
# arguments of `glint port check`; exits the script with 77 (skipped) when the port cannot
# open its device, 1 (naming WHAT) when a render fails.
render_scenes() {
  local what=$1 gl=$2 src=$3 out=$4 rc n
  shift 4
  bash "$src/tests/port/render_candidate.sh" "$gl" "$src" "$out" "$@"
  rc=$?
  [ $rc -eq 77 ] && exit 77
  [ $rc -eq 0 ] || { echo "the $what failed to render" >&2; exit 1; }
  only=()
  for n in "$@"; do only+=(--only "$n"); done
}
