#!/usr/bin/env bash
# scripts/sweep as a user runs it: a two-scene sweep with tiny renders under
# GNU parallel, its summary.csv (rows in id order, columns, statuses), the
# contact sheet (a PNG of a sensible size), --resume redoing nothing, and a
# bad sweep file refused.
#   sweep_test.sh PROGRAM SCENES_DIR WORKDIR
# Exit 77 (skipped) without GNU parallel or ImageMagick's montage.
set -euo pipefail
source "$(dirname "$0")/sweep_setup.sh"
# Scenes relative to the sweep file; default.json without jumps has no path
# (lane.json walks either way; grid.json, corner to corner, has no walking
# path without jumps under natural arms and the facing limit).
cp "$scenes/default.json" "$scenes/lane.json" "$work/"
cat >"$work/sweep.json" <<'JSON'
{"scenes": ["default.json", "lane.json"],
 "set": {"/moves/jumps": [true, false], "/moves/turn_threshold_deg": [45]},
 "render": {"size": "64x36", "frames": "0-1"}}
JSON
umask 022
"$root/scripts/sweep" "$work/sweep.json" "$work/out" --jobs 2 --batch 3 >"$work/sweep.log" ||
  fail "sweep exited $? ($(cat "$work/sweep.log"))"
# What the sweep writes is for others to read: the mode a new file gets under the umask, not mkstemp's 0600.
for f in summary.csv batches contact.txt report.html; do
  mode=$(stat -c %a "$work/out/$f")
  [ "$mode" = 644 ] || fail "$f has mode $mode under umask 022, expected 644"
done
grep -q 'sweep: 4 variant(s): 3 found, 1 no_path' "$work/sweep.log" || fail "tally: $(cat "$work/sweep.log")"
[ "$(wc -l <"$work/out/batches")" -eq 2 ] || fail "4 variants in batches of 3 should make 2 batches"
python3 - "$work" <<'PY' || fail "summary or contact sheet wrong"
import csv, os, struct, sys
work = sys.argv[1]
out = os.path.join(work, "out")
rows = list(csv.reader(open(os.path.join(out, "summary.csv"))))
assert rows[0] == ["variant", "scene", "overrides", "status", "moves", "walks", "jumps", "turns", "expanded",
                   "plan ms", "frames", "render s", "fps"], rows[0]
body = rows[1:]
assert [r[0] for r in body] == ["v0000", "v0001", "v0002", "v0003"], body
# Scenes outermost, then the set keys in file order, the last fastest.
assert [os.path.basename(r[1]) for r in body] == ["default.json", "default.json", "lane.json", "lane.json"]
assert all(os.path.isabs(r[1]) for r in body)
assert [r[2] for r in body] == ["/moves/jumps=true /moves/turn_threshold_deg=45",
                                "/moves/jumps=false /moves/turn_threshold_deg=45"] * 2, body
assert [r[3] for r in body] == ["found", "no_path", "found", "found"], body
for r in body:
    if r[3] == "no_path":  # measured: the search only; the rest is empty, not 0
        assert r[4:8] == [""] * 4 and r[10:] == [""] * 3 and int(r[8]) >= 0 and float(r[9]) >= 0, r
        continue
    assert int(r[4]) == int(r[5]) + int(r[6]), r
    assert r[10] == "2", r
    float(r[9]); float(r[11]); float(r[12])
head = open(os.path.join(out, "contact.png"), "rb").read(24)
assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR"
w, h = struct.unpack(">II", head[16:24])
# 3 rendered variants and the no_path one's blank tile: 2 a row, first and last frame each: 4 tiles of
# 64 px (+ borders) by 2 rows of 36 (+ labels).
assert 4 * 64 <= w <= 4 * 64 + 80 and 2 * 36 <= h <= 2 * 36 + 120, (w, h)
print("summary.csv: 4 rows; contact.png %dx%d" % (w, h))
PY
# --resume: every batch is in the joblog, nothing runs again.
before=$(stat -c %Y "$work/out/v0000/result.json")
sleep 1
"$root/scripts/sweep" "$work/sweep.json" "$work/out" --resume >"$work/resume.log" || fail "resume exited $?"
[ "$(stat -c %Y "$work/out/v0000/result.json")" = "$before" ] || fail "--resume ran v0000 again"
[ "$(grep -c '^[0-9]' "$work/out/joblog")" -eq 2 ] || fail "the joblog should list 2 batches"
# A bad sweep file: exit 2, naming the field.
echo '{"scenes": ["default.json"], "set": {"/moves/jumps": true}}' >"$work/bad.json"
set +e
message=$("$root/scripts/sweep" "$work/bad.json" "$work/bad" 2>&1)
status=$?
set -e
if [ $status -ne 2 ] || ! grep -q 'bad.json: /set/~1moves~1jumps: must be a non-empty array' <<<"$message"; then
  fail "bad sweep file: exit $status, $message"
fi
# report.html (no browser here: tests/reports checks it in chromium): one row a
# variant, the overrides as columns, nothing fetched from the network, the
# thumbnails' links to frames that exist, a plot for the one key with two
# values, blanks where a variant measured nothing.
python3 - "$work/out" <<'PY' || fail "report.html wrong"
import html.parser, os, re, sys
out = sys.argv[1]
text = open(os.path.join(out, "report.html"), encoding="utf-8").read()
assert not re.search(r"https?://", text, re.I), re.search(r".{40}https?://.{40}", text, re.I)
class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self.headers, self.links, self.images, self.cells, self.where = [], [], [], [], [], None
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tr" and "data-variant" in a:
            self.rows.append(a["data-variant"])
            self.cells.append([])
        elif tag in ("th", "td"):
            self.where = tag
            if tag == "td":
                self.cells[-1].append("")
            else:
                self.headers.append("")
        elif tag == "a":
            self.links.append(a["href"])
        elif tag == "img":
            self.images.append(a)
    def handle_endtag(self, tag):
        if tag in ("th", "td"):
            self.where = None
    def handle_data(self, data):
        if self.where == "th":
            self.headers[-1] += data
        elif self.where == "td":
            self.cells[-1][-1] += data
page = Page()
page.feed(text)
assert page.rows == ["v0000", "v0001", "v0002", "v0003"], page.rows
assert page.headers[:5] == ["variant", "scene", "/moves/jumps", "/moves/turn_threshold_deg", "status"], page.headers
assert [c[2] for c in page.cells] == ["true", "false"] * 2, page.cells
assert [c[4] for c in page.cells] == ["found", "no_path", "found", "found"], page.cells
moves = page.headers.index("moves")
assert page.cells[1][moves] == "" and page.cells[0][moves] != "", page.cells
thumbs = [i for i in page.images if "plot" not in i.get("class", "")]
plots = [i for i in page.images if "plot" in i.get("class", "")]
assert len(thumbs) == 6 and all(i["loading"] == "lazy" for i in thumbs), thumbs
for href in [i["src"] for i in thumbs] + [l for l in page.links if "/frames/" in l]:
    assert not href.startswith("/") and os.path.isfile(os.path.join(out, href)), href
assert [i["src"] for i in plots] == ["report-plot-1.png"], plots
assert open(os.path.join(out, "report-plot-1.png"), "rb").read(8) == b"\x89PNG\r\n\x1a\n"
print("report.html: 4 rows, 6 thumbnails, 1 plot")
PY
echo "sweep: summary, contact sheet, report, resume and errors as expected"
