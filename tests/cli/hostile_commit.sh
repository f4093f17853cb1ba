#!/usr/bin/env bash
# hostile_commit.sh GLINT SOURCE SCRATCH: files a failed run must not touch (issue 26).
#  1. A target that cannot be replaced (immutable, chattr +i; or, where that is not to be had,
#     another user's file in a sticky folder, the run as nobody): `render -o d/a.exr --png
#     d/b.png` fails and leaves a.exr as it was. At e223b93 it replaced a.exr, then failed.
#  2. A 244-byte output name, valid, failed with "File name too long" (the temporary's ~20
#     extra bytes).
#  3. SIGINT, SIGTERM and SIGHUP during `render --frames` leave no temporary, and the run ends
#     by the signal (128 + N). At e223b93 up to 31 were left.
#  4. `port check --junit J --report R` whose report cannot be written writes no JUnit file
#     (at e223b93 a "0 failures" verdict, then the report's error).
# KEEP_GOING=1 runs every case and counts the failures.
set -u
glint=$1 src=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
. "$(dirname "${BASH_SOURCE[0]}")/fail_counting.sh"
tiny=$src/tests/data/tiny.json
rotating=$src/tests/data/rotating_sphere.json
leftovers() { find "$@" -name '*glint-tmp*' 2>/dev/null; }

# 1. An output that cannot be replaced.
mkdir d
"$glint" render "$tiny" -o d/a.exr --size 8x8 || fail "first render"
cp d/a.exr a.before
echo "not to be replaced" > d/b.png
if [ "$(id -u)" -eq 0 ] && chattr +i d/b.png 2>/dev/null; then
  how="immutable"
  out=$("$glint" render "$tiny" -o d/a.exr --png d/b.png --size 16x16 2>&1); rc=$?
  chattr -i d/b.png
elif [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null; then
  how="another user's, in a sticky folder"
  chmod 1777 d && chown nobody d/a.exr
  out=$(setpriv --reuid=nobody --regid=nogroup --clear-groups \
        "$glint" render "$tiny" -o d/a.exr --png d/b.png --size 16x16 2>&1); rc=$?
else
  how=""
  echo "hostile_commit.sh: part 1 not run: needs root for chattr +i or setpriv"
fi
if [ -n "$how" ]; then
  echo "b.png $how: exit $rc: $out"
  [ "$rc" -eq 1 ] || fail "render onto an unreplaceable --png: exit $rc, wanted 1"
  grep -q "d/b.png: cannot be replaced .*no output of this run was written" <<<"$out" ||
    fail "the error does not name b.png and say nothing was written: $out"
  cmp -s d/a.exr a.before || fail "a failed run replaced a.exr"
  [ "$(cat d/b.png)" = "not to be replaced" ] || fail "b.png changed"
  [ -z "$(leftovers d)" ] || fail "temporaries left: $(leftovers d)"
fi

# 2. A long, valid output name.
long=$(printf 'n%.0s' $(seq 240)).exr
"$glint" render "$tiny" -o "$long" --size 8x8 2>err.txt || fail "a ${#long}-byte name: $(cat err.txt)"
[ -f "$long" ] || fail "no ${#long}-byte output"
[ -z "$(leftovers .)" ] || fail "temporaries left: $(leftovers .)"

# 3. Signals during a range of frames: no temporary left, the run ends by the signal. Job
# control on, so that the background run does not start with SIGINT ignored (as a script's
# background jobs do), and a run started under nohup keeps ignoring SIGHUP.
set -m
for sig in INT TERM HUP; do
  mkdir -p "sig-$sig"
  "$glint" render "$rotating" --size 256x256 -o "sig-$sig/f_%04d.exr" --png "sig-$sig/f_%04d.png" \
    --dump "sig-$sig/dump" --frames 0:60 --threads 1 2> "sig-$sig/err.txt" &
  pid=$!
  for _ in $(seq 600); do  # up to 60 s for four frames
    grep -q "frame 3 " "sig-$sig/err.txt" 2>/dev/null && break
    sleep 0.1
  done
  staged=$(leftovers "sig-$sig" | wc -l)
  kill -"$sig" "$pid"
  wait "$pid"; rc=$?
  want=$((128 + $(kill -l "$sig")))
  echo "SIG$sig after 4 frames ($staged temporaries on disk): exit $rc"
  [ "$staged" -gt 0 ] || fail "SIG$sig: no temporary was on disk when the signal came (too late?)"
  [ "$rc" -eq "$want" ] || fail "SIG$sig: exit $rc, wanted $want"
  [ -z "$(leftovers "sig-$sig")" ] || fail "SIG$sig: $(leftovers "sig-$sig" | wc -l) temporaries left"
  [ -z "$(find "sig-$sig" -name 'f_*')" ] || fail "SIG$sig: a frame was committed"
done
mkdir -p nohup
nohup "$glint" render "$rotating" --size 64x64 -o nohup/f_%04d.exr --frames 0:5 --threads 1 \
  2> nohup/err.txt > /dev/null &
pid=$!
for _ in $(seq 600); do grep -q "frame 1 " nohup/err.txt 2>/dev/null && break; sleep 0.05; done
kill -HUP "$pid"
wait "$pid"; rc=$?
[ "$rc" -eq 0 ] || fail "under nohup, SIGHUP ended the run (exit $rc)"
[ -f nohup/f_0005.exr ] || fail "under nohup, the run did not commit its frames"
set +m

# 4. The verdict is written last, and only when everything else was.
mkdir -p cand/sphere_phong
cp "$src/golden/sphere_phong/image.exr" cand/sphere_phong/
touch blocker
out=$("$glint" port check --candidate cand --golden "$src/golden" --only sphere_phong \
      --report blocker/report --junit verdict.xml 2>&1); rc=$?
echo "report under a file: exit $rc: $out"
[ "$rc" -ne 0 ] || fail "a check whose report cannot be written passed"
[ ! -e verdict.xml ] || fail "the JUnit verdict was written though the report was not"
"$glint" port check --candidate cand --golden "$src/golden" --only sphere_phong \
  --report report --junit verdict.xml >/dev/null || fail "the check itself fails"
[ -f verdict.xml ] && [ -f report/index.html ] || fail "no verdict or report from a good run"
[ -z "$(leftovers .)" ] || fail "temporaries left: $(leftovers .)"

[ "$failures" -eq 0 ] || { echo "hostile_commit.sh: $failures case(s) failed" >&2; exit 1; }
echo "hostile_commit.sh: ok"
