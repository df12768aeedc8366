#!/usr/bin/env bash
# Makes a compare report with one pair of each kind the page must show: a
# pass, a fail, an unreadable (truncated) frame, a frame missing from the
# new side, and an EXR pass (shown as a PNG); images made with oiiotool
# (openimageio-tools). Then checks what
# can be checked without a browser: compare's exit code, the page is
# self-contained (no http:// or https:// anywhere, the data inlined, every
# src and href an existing file in the report folder), the same inputs give
# the same page byte for byte, nothing temporary is left, a second run
# replaces the report (and removes what a killed run left, keeping a live
# run's), and a folder that is not a report is not replaced.
#   make_report.sh LIONDANCE OUT     (the report: OUT/report/index.html)
set -euo pipefail
bin=$1
out=$2
rm -rf "$out"
mkdir -p "$out/ref" "$out/new"
fail() {
  echo "FAIL: $*"
  exit 1
}
oiio() { oiiotool "$@" -d uint8; }
# 160x90 (a frame's shape): a gradient, so that reference and new differ visibly.
oiio --pattern fill:topleft=0.1,0.2,0.5:topright=0.9,0.6,0.2:bottomleft=0.1,0.5,0.2:bottomright=0.8,0.8,0.8 160x90 3 \
  -o "$out/ref/frame_0000.png"
for f in frame_0001 frame_0002 frame_0003; do cp "$out/ref/frame_0000.png" "$out/ref/$f.png"; done
cp "$out/ref/frame_0000.png" "$out/new/frame_0000.png"  # pass
oiio "$out/ref/frame_0000.png" --fill:color=1,0,0 40x30+100+20 -o "$out/new/frame_0001.png"  # fail
head -c 300 "$out/ref/frame_0000.png" >"$out/new/frame_0002.png"  # unreadable: truncated
# frame_0003.png: missing from new/
oiiotool --pattern fill:top=0.1,0.2,0.9:bottom=0.9,0.4,0.1 48x27 3 -d half -o "$out/ref/frame_0004.exr"
cp "$out/ref/frame_0004.exr" "$out/new/frame_0004.exr"

code=0
"$bin" compare "$out/ref" "$out/new" --report "$out/report" --json "$out/report.json" >"$out/compare.log" || code=$?
cat "$out/compare.log"
[ "$code" -eq 4 ] || fail "compare exited $code, expected 4 (missing and unreadable frames)"
page=$out/report/index.html
[ -s "$page" ] || fail "no $page"
grep -q "^report: $out/report/index.html$" "$out/compare.log" || fail "compare does not say where the report is"
# Self-contained: no network reference of any kind.
if grep -Einq 'https?://|//[a-z0-9.-]+\.[a-z]{2,}/|@import|url\(' "$page"; then
  grep -Ein 'https?://|//[a-z0-9.-]+\.[a-z]{2,}/|@import|url\(' "$page" | head -5
  fail "$page refers to something outside the report folder"
fi
/usr/bin/python3 - "$page" "$out/report" "$out/report.json" <<'PY'
import html.parser, json, os, sys, urllib.parse
page, folder, report_json = sys.argv[1:4]
text = open(page, encoding="utf-8").read()

class Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.data, self.in_data, self.lazy, self.imgs, self.rows = [], None, False, 0, 0, 0
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.imgs += 1
            self.lazy += a.get("loading") == "lazy"
        if tag == "section" and "pair" in a.get("class", "").split():
            self.rows += 1
        for key in ("src", "href"):
            if key in a:
                self.refs.append(a[key])
        if tag == "script" and a.get("id") == "compare-data":
            self.in_data = True
        elif tag == "script" and "src" in a:
            sys.exit(f"FAIL: a script is not inline: {a['src']}")
        if tag == "link" and a.get("rel") == "stylesheet":
            sys.exit(f"FAIL: a stylesheet is not inline: {a.get('href')}")
    def handle_endtag(self, tag):
        self.in_data = False
    def handle_data(self, data):
        if self.in_data:
            self.data = (self.data or "") + data

p = Refs()
p.feed(text)
if p.data is None:
    sys.exit("FAIL: the data is not inlined (no <script id=compare-data>)")
data = json.loads(p.data)
if data != json.load(open(report_json)):
    sys.exit("FAIL: the inlined data is not the --json report")
if data["format"] != "liondance-compare/1" or len(data["pairs"]) != 5:
    sys.exit("FAIL: the inlined data does not list the 5 pairs")
if p.rows != 5:
    sys.exit(f"FAIL: {p.rows} rows, expected 5")
if p.imgs == 0 or p.lazy != p.imgs:
    sys.exit(f"FAIL: {p.imgs - p.lazy} of {p.imgs} images are not loading=lazy")
for ref in p.refs:
    if ref.startswith("#") or ref.startswith("data:"):
        continue
    target = os.path.join(folder, urllib.parse.unquote(ref))
    if ":" in ref or ref.startswith("/") or ".." in ref.split("/") or not os.path.isfile(target):
        sys.exit(f"FAIL: {ref} is not a file in the report folder")
print(f"page: {len(text)} bytes, {p.rows} rows, {p.imgs} images (all lazy), {len(p.refs)} references, all local")
PY
# Reference, new and difference of the compared pairs; the existing side of the others.
for f in ref/frame_0000.png new/frame_0000.png diff/frame_0000.png ref/frame_0001.png new/frame_0001.png \
  diff/frame_0001.png ref/frame_0002.png ref/frame_0003.png ref/frame_0004.exr.png new/frame_0004.exr.png \
  diff/frame_0004.exr.png; do
  [ -f "$out/report/$f" ] || fail "no $f in the report"
done
[ ! -e "$out/report/new/frame_0002.png" ] || fail "the unreadable frame was copied into the report"
# No temporaries left beside it; deterministic; a second run swaps in a new report.
leftovers=$(find "$out" -maxdepth 1 -name '.*tmp-*')
[ -z "$leftovers" ] || fail "temporaries left: $leftovers"
# The EXR is shown as a PNG of its size.
info=$(oiiotool --info "$out/report/ref/frame_0004.exr.png")
grep -q '48 x   27, 3 channel, uint8 png' <<<"$info" || fail "the EXR's preview is not a 48x27 8-bit PNG: $info"
cp "$page" "$out/first.html"
touch "$out/report/stale"
# What a killed run left (a pid that is gone) is removed; a live run's (this shell's) is kept.
host=$(hostname)
mkdir -p "$out/.report.tmp-$host-999999999-0/ref" "$out/.report.tmp-$host-$$-0"
"$bin" compare "$out/ref" "$out/new" --report "$out/report" >/dev/null || true
cmp "$out/first.html" "$page" || fail "the same compare wrote a different page"
[ ! -e "$out/report/stale" ] || fail "the second run did not replace the report folder"
[ ! -e "$out/.report.tmp-$host-999999999-0" ] || fail "a killed run's temporary report was not removed"
[ -d "$out/.report.tmp-$host-$$-0" ] || fail "a live run's temporary report was removed"
rmdir "$out/.report.tmp-$host-$$-0"
leftovers=$(find "$out" -maxdepth 1 -name '.*tmp-*')
[ -z "$leftovers" ] || fail "temporaries left after replacing: $leftovers"
# A folder that is not a report (files, no index.html) is not replaced: exit 6.
mkdir -p "$out/precious"
echo keep >"$out/precious/notes.txt"
code=0
"$bin" compare "$out/ref" "$out/new" --report "$out/precious" >"$out/precious.log" 2>&1 || code=$?
[ "$code" -eq 6 ] || fail "--report over a folder of other files exited $code, expected 6"
grep -q "holds other files" "$out/precious.log" || fail "no reason given for refusing $out/precious"
[ -f "$out/precious/notes.txt" ] || fail "the folder of other files was touched"
echo "compare report: OK ($page)"
