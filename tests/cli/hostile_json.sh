#!/usr/bin/env bash
# hostile_json.sh GLINT SOURCE SCRATCH: every JSON input of every command goes through the one
# reader with limits (src/core/json_file.h). Issue 26's reproductions, each with the exit code
# the README promises and one line naming the file (and the place): FIFOs (which hung in
# open), documents 10,000 and 100,000 deep (SIGSEGV), 1e999 and 400-digit integers, a
# directory in a file's place (exit 1 with a bare nlohmann message), duplicate keys and bytes
# after a NUL (which passed). Every command runs under `timeout`, so a hang fails the test.
set -u
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
# KEEP_GOING=1 runs every case and counts the failures (for before/after tables).
. "$(dirname "${BASH_SOURCE[0]}")/fail_counting.sh"
expect() {  # CODE REGEX ARGS...
  local code=$1 regex=$2; shift 2
  out=$(timeout 20 "$glint" "$@" 2>&1); rc=$?
  echo "glint $* -> $rc: $out" | head -c 600; echo
  if [ "$rc" -ne "$code" ]; then fail "glint $*: exit $rc, wanted $code"; return; fi
  grep -qE -- "$regex" <<<"$out" || fail "glint $*: output does not match /$regex/"
}
golden=$src/golden
good=$golden/table_knot/projectors.json
cd "$dir" || exit 1

# glint diff A.json B.json: a bad input is a file error (4), named.
mkfifo fifo.json
expect 4 "FILE ERROR: fifo.json: not a regular file \(a FIFO\)" diff fifo.json "$good"
python3 -c "print('[' * 10000 + ']' * 10000)" > deep.json
expect 4 "FILE ERROR: deep.json: /0/0/0/.*: nested deeper than 64 arrays and objects" diff deep.json deep.json
python3 -c "print('[' * 100000 + ']' * 100000)" > deeper.json
expect 4 "FILE ERROR: deeper.json: .*nested deeper than 64" diff deeper.json deeper.json
printf '{"a": [1,\n 1e999]}\n' > huge.json
expect 4 "FILE ERROR: huge.json: line 2: number 1e999 is beyond double's range" diff huge.json "$good"
python3 -c "print('{\"a\": ' + '9' * 400 + '}')" > digits.json
expect 4 "FILE ERROR: digits.json: line 1: number 9999.* is beyond double's range" diff digits.json "$good"
mkdir folder.json
expect 4 "FILE ERROR: folder.json: is a directory, not a regular file" diff folder.json "$good"
printf '{"a": 1, "a": 2}' > twice.json
printf '{"a": 2}' > once.json
expect 4 "FILE ERROR: twice.json: /a: duplicate key" diff twice.json once.json
printf '{"a": 2}\0{"a": 3}' > nul.json
expect 4 "FILE ERROR: nul.json: line 1: NUL byte at offset 8" diff nul.json once.json
expect 0 "^PASS" diff once.json once.json

# glint port check: a candidate document that cannot be read makes its scene FAIL, named;
# a bad manifest is bad input (2), named.
mkdir -p cand/table_knot
cp "$golden/table_knot/image.exr" "$golden/table_knot/curvature.json" cand/table_knot/
mkfifo cand/table_knot/projectors.json
expect 1 "FAIL table_knot.*cand/table_knot/projectors.json: not a regular file \(a FIFO\)" \
  port check --candidate cand --golden "$golden" --only table_knot
rm cand/table_knot/projectors.json
cp deep.json cand/table_knot/projectors.json
expect 1 "FAIL table_knot.*projectors.json: /0/0/.*nested deeper than 64" \
  port check --candidate cand --golden "$golden" --only table_knot
cp huge.json cand/table_knot/projectors.json
expect 1 "FAIL table_knot.*projectors.json: line 2: number 1e999 is beyond double's range" \
  port check --candidate cand --golden "$golden" --only table_knot
rm cand/table_knot/projectors.json && mkdir cand/table_knot/projectors.json
expect 1 "FAIL table_knot.*projectors.json: is a directory" \
  port check --candidate cand --golden "$golden" --only table_knot
rmdir cand/table_knot/projectors.json
python3 - "$good" cand/table_knot/projectors.json <<'EOF'
import sys
text = open(sys.argv[1]).read()
# The golden document with its first key given twice.
open(sys.argv[2], "w").write(text.replace("{", '{"version": 0, ', 1))
EOF
expect 1 "FAIL table_knot.*projectors.json: /version: duplicate key" \
  port check --candidate cand --golden "$golden" --only table_knot
{ cat "$good"; printf '\0 and more'; } > cand/table_knot/projectors.json
expect 1 "FAIL table_knot.*projectors.json: line [0-9]+: NUL byte" \
  port check --candidate cand --golden "$golden" --only table_knot
cp "$good" cand/table_knot/projectors.json
expect 0 "^PASS table_knot" port check --candidate cand --golden "$golden" --only table_knot
mkfifo manifest-fifo.json
expect 2 "manifest-fifo.json: not a regular file \(a FIFO\)" \
  port check --candidate cand --golden "$golden" --only table_knot --manifest manifest-fifo.json
printf '{"default": {"image": {"fail": 1e999}}}' > manifest-huge.json
expect 2 "manifest-huge.json: line 1: number 1e999 is beyond double's range" \
  port check --candidate cand --golden "$golden" --only table_knot --manifest manifest-huge.json
mkdir manifest-dir.json
expect 2 "manifest-dir.json: is a directory" \
  port check --candidate cand --golden "$golden" --only table_knot --manifest manifest-dir.json

# glint golden check: a FIFO among a golden scene's documents or as its manifest.
mkdir -p gold/table_knot
cp "$golden/manifest.json" gold/
cp "$golden/table_knot/image.exr" "$golden/table_knot/highlight.exr" "$golden/table_knot/curvature.json" gold/table_knot/
mkfifo gold/table_knot/projectors.json
expect 1 "ERROR table_knot.*gold/table_knot/projectors.json: not a regular file \(a FIFO\)" \
  golden check --scenes "$src/scenes" --golden gold --only table_knot
rm gold/table_knot/projectors.json && cp "$golden/table_knot/projectors.json" gold/table_knot/
expect 0 "^PASS table_knot" golden check --scenes "$src/scenes" --golden gold --only table_knot
mv gold/manifest.json gold/manifest.real && mkfifo gold/manifest.json
expect 2 "gold/manifest.json: not a regular file \(a FIFO\)" \
  golden check --scenes "$src/scenes" --golden gold --only table_knot

# A scene: deep nesting and a 1e999 are bad input (2), named.
python3 -c "print('{\"mesh\": {\"procedural\": \"sphere\"}, \"comment\": ' + '[' * 100000 + ']' * 100000 + '}')" > deep_scene.json
expect 2 "deep_scene.json: /comment/0/0/.*nested deeper than 64" render deep_scene.json -o x.exr
[ "$failures" -eq 0 ] || { echo "hostile_json.sh: $failures case(s) failed" >&2; exit 1; }
echo "hostile_json.sh: ok"
