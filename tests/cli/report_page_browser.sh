#!/usr/bin/env bash
# report_page_browser.sh GLINT SCRATCH: a report page is safe to open, whatever the names and
# texts it shows (issue 26). Scenes named like the issue's (`<img src=x onerror=...>`,
# `javascript:alert(1)<!--`, bytes that are not UTF-8, a newline), a forged part whose free
# texts carry script, merged: headless Chromium loads each page with a checker appended
# after it, which counts, once the page has loaded, the links and images that are not plain
# files of the report, the elements with an on* attribute, the scripts other than itself, and
# whether a payload ran (it marks <body data-pwned>), and the images that did not load (a
# folder name must reach the file system as it is written). All must be zero. The JSON is valid
# UTF-8 and the JUnit file valid XML. Chromium (Debian `chromium`, tools/setup.sh) missing:
# skipped, exit 77, saying so.
set -u
glint=$1 dir=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "report_page_browser.sh: skipped: no chromium on PATH (Debian package chromium; tools/setup.sh installs it)"
  exit 77
fi
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
fail() { echo "report_page_browser.sh: FAILED: $*" >&2; exit 1; }

scene() { echo "{\"image\": {\"width\": 8, \"height\": 8}, \"material\": {\"albedo\": [$1, 0.3, 0.3]},
  \"mesh\": {\"procedural\": \"sphere\", \"resolution_u\": 8, \"resolution_v\": 4}}"; }
mkdir -p scenes golden
payload="<img src=x onerror=document.body.setAttribute('data-pwned',1)>"
scene 0.8 > "scenes/$payload.json"
scene 0.5 > "scenes/javascript:alert(1)<!--.json"
scene 0.4 > "$(printf 'scenes/bad\xff\nname"q.json')"
scene 0.3 > "scenes/plain.json"
"$glint" golden update --scenes scenes --golden golden >/dev/null || fail "golden update"
echo '{}' > golden/manifest.json
# Every scene FAILs (another albedo), so that messages and figures show on the page.
sed -i 's/\[0\.[0-9]/[0.9/' scenes/*.json
"$glint" golden check --scenes scenes --golden golden --report report --junit junit.xml > check.txt
[ $? -eq 1 ] || fail "golden check: exit $?, wanted 1"
if grep -q "$(printf '\xff')" check.txt; then fail "a raw non-UTF-8 byte reached the terminal"; fi
grep -q 'FAIL bad\\xffname"q' check.txt && fail "a newline in a name reached the terminal raw"
grep -q 'FAIL bad\\xff\\x0aname"q' check.txt || fail "the console does not show the name escaped"
python3 -c "import json,sys; json.load(open('report/report.json', encoding='utf-8'))" || fail "report.json is not UTF-8 JSON"
python3 -c "import xml.etree.ElementTree as E; E.parse('junit.xml')" || fail "junit.xml is not XML"

# A forged part: every free text (which the checks of report_part.h cannot constrain) holds
# script; merged, its page must run none of it.
mkdir -p forged && cp -r report/* forged/
python3 - report/report.json forged/report.json "$payload" <<'EOF'
import json, os, sys
j = json.load(open(sys.argv[1]))
p = sys.argv[3]
attr = '" onmouseover="document.body.setAttribute(\'data-pwned\',2)" x="'
for k in ("command", "commit", "manifest", "golden", "candidate"):
    j[k] = p + attr + "</title><script>document.body.setAttribute('data-pwned',3)</script>"
for s in j["scenes"]:
    s["message"] = p + "<script>document.body.setAttribute('data-pwned',4)</script>" + attr
    s["files"]["golden"] = "javascript:document.body.setAttribute('data-pwned',5)"
    s["figures"] = p
    for d in s["documents"]:
        d["differences"] = [p]
os.makedirs(os.path.dirname(sys.argv[2]), exist_ok=True)
json.dump(j, open(sys.argv[2], "w"))
EOF
"$glint" report merge forged -o merged > merge.txt; rc=$?
[ $rc -eq 1 ] || { cat merge.txt; fail "merge of the forged part: exit $rc, wanted 1 (every scene failed)"; }

checker='<script>window.addEventListener("load", () => {
  const links = [...document.querySelectorAll("a[href], img[src]")]
    .filter(e => new URL(e.href || e.src).protocol !== "file:");
  const handlers = [...document.querySelectorAll("*")]
    .filter(e => [...e.attributes].some(a => a.name.startsWith("on")));
  const scripts = document.querySelectorAll("script").length - 1;
  const broken = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).length;
  document.title = "CHECKED links " + links.length + " handlers " + handlers.length +
    " scripts " + scripts + " ran " + (document.body.getAttribute("data-pwned") || "none") +
    " broken " + broken;
});</script>'
for page in report/index.html merged/index.html; do
  checked="${page%.html}-checked.html"
  { cat "$page"; echo "$checker"; } > "$checked"
  title=$(timeout 120 "$browser" --headless --no-sandbox --disable-gpu --virtual-time-budget=2000 \
            --dump-dom "file://$PWD/$checked" 2>/dev/null | grep -o '<title>[^<]*</title>' | head -1)
  echo "$page: $title"
  [ "$title" = "<title>CHECKED links 0 handlers 0 scripts 0 ran none broken 0</title>" ] ||
    fail "$page: $title (wanted no foreign link, handler, script, none that ran, every image shown)"
done
echo "report_page_browser.sh: ok"
