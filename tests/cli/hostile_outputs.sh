#!/usr/bin/env bash
# hostile_outputs.sh GLINT DATA SCRATCH: the outputs of one run are committed together or not
# at all; frame names are never truncated; an output is never one of the run's inputs;
# temporaries are hidden and never end in the output's extension.
set -u
glint=$1 data=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "hostile_outputs: $*" >&2; exit 1; }
sum() { cat "$@" | md5sum; }

# A failed run must not replace --png when -o is a directory.
echo keep > "$dir/keep.png"
mkdir "$dir/out.exr"
"$glint" render "$data/tiny.json" -o "$dir/out.exr" --png "$dir/keep.png" && fail "render into a directory succeeded"
[ "$(cat "$dir/keep.png")" = keep ] || fail "keep.png was replaced by a failed run"

# A render that fails after --dump started leaves the dump as it was.
"$glint" render "$data/rotating_sphere.json" --size 32x32 -o "$dir/a.exr" --dump "$dir/dump" || fail "first dump render failed"
before=$(sum "$dir/a.exr" "$dir"/dump/*)
touch "$dir/blocker"
"$glint" render "$data/rotating_sphere.json" --size 32x32 --frame 3 -o "$dir/a.exr" --dump "$dir/dump" \
  --png "$dir/blocker/a.png" 2>"$dir/err.txt" && fail "render with an unwritable --png succeeded"
cat "$dir/err.txt"
[ "$(sum "$dir/a.exr" "$dir"/dump/*)" = "$before" ] || fail "a failed run replaced -o or the dump"
# The error names the output, not a temporary.
grep -q "blocker/a.png" "$dir/err.txt" || fail "the error does not name the output"
if grep -q "glint-tmp" "$dir/err.txt"; then fail "the error names a temporary"; fi

# Frame names are formatted whole: 40 digits, three frames, three files.
"$glint" render "$data/rotating_sphere.json" --size 16x16 -o "$dir/f_%040d.exr" --frames 0:2 2>/dev/null ||
  fail "wide pattern failed"
for k in 0 1 2; do
  name=$(printf "f_%040d.exr" "$k")
  [ -f "$dir/$name" ] || fail "missing $name"
done

# An output that is one of the run's inputs.
cp "$dir/a.exr" "$dir/b.exr"
"$glint" render "$data/tiny.json" -o "$dir/c.exr" --png "$dir/c.png" || fail "png render failed"
cp "$dir/c.png" "$dir/d.png"
out=$("$glint" diff "$dir/c.png" "$dir/d.png" -o "$dir/c.png" 2>&1); rc=$?
echo "$out"
[ "$rc" -eq 2 ] || fail "diff -o A: exit $rc, wanted 2"
grep -q "would overwrite the input" <<<"$out" || fail "diff -o A: wrong message"
cmp -s "$dir/c.png" "$dir/d.png" || fail "diff -o A replaced A"

# glint curvature: --ply onto the mesh it reads.
"$glint" curvature procedural:sphere --ply "$dir/sphere.ply" >/dev/null || fail "curvature --ply failed"
cp "$dir/sphere.ply" "$dir/sphere_copy.ply"
out=$("$glint" curvature "$dir/sphere.ply" --ply "$dir/sphere.ply" 2>&1); rc=$?
echo "$out"
[ "$rc" -eq 2 ] || fail "curvature --ply onto its input: exit $rc, wanted 2"
cmp -s "$dir/sphere.ply" "$dir/sphere_copy.ply" || fail "curvature replaced its input"

# No temporary anywhere, and none would match an extension glob.
leftover=$(find "$dir" -name '*glint-tmp*')
[ -z "$leftover" ] || fail "temporaries left: $leftover"
echo ok
