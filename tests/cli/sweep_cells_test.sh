#!/usr/bin/env bash
# scripts/sweep where a user meets the defaults and the variants that stop
# early: a key that indexes an array the scene leaves to its default
# ("/planner/weights/3" on default.json) gives the same plans as the old
# workaround (a one-value base list first); a no_path and a bad_input
# variant leave summary.csv's unmeasured cells empty (csv reads "", not 0)
# and result.json without those keys; the contact sheet labels each tile
# with its overrides, and the status where there is no frame (contact.txt).
#   sweep_cells_test.sh PROGRAM SCENES_DIR WORKDIR
# Exit 77 (skipped) without GNU parallel or ImageMagick's montage.
set -euo pipefail
source "$(dirname "$0")/sweep_setup.sh"
cp "$scenes/default.json" "$scenes/unreachable.json" "$work/"

# The same sweep with and without the workaround.
cat >"$work/with.json" <<'JSON'
{"scenes": ["default.json"], "set": {"/planner/weights": [[1, 1, 1, 4]], "/planner/weights/3": [2, 8]}}
JSON
cat >"$work/without.json" <<'JSON'
{"scenes": ["default.json"], "set": {"/planner/weights/3": [2, 8]}}
JSON
for s in with without; do
  "$root/scripts/sweep" "$work/$s.json" "$work/$s" --jobs 1 >"$work/$s.log" ||
    fail "sweep $s exited $? ($(cat "$work/$s.log"))"
  grep -q 'sweep: 2 variant(s): 2 found' "$work/$s.log" || fail "$s: $(cat "$work/$s.log")"
done
python3 - "$work" <<'PY' || fail "the plans without the workaround differ"
import json, os, sys
work = sys.argv[1]
for vid, weight in (("v0000", 2), ("v0001", 8)):
    a = json.load(open(os.path.join(work, "with", vid, "plan.json")))
    b = json.load(open(os.path.join(work, "without", vid, "plan.json")))
    assert b["overrides"] == ["/planner/weights/3=%d" % weight], b["overrides"]
    assert a["overrides"] == ["/planner/weights=[1,1,1,4]", "/planner/weights/3=%d" % weight], a["overrides"]
    del a["overrides"], b["overrides"]
    assert a == b, vid
    assert b["moves"], vid
# Different weights, different searches: the override reached the planner.
plans = [json.load(open(os.path.join(work, "without", v, "plan.json"))) for v in ("v0000", "v0001")]
assert [p["stats"] for p in plans][0] != plans[1]["stats"] or plans[0]["moves"] != plans[1]["moves"], plans
print("plans without the workaround: the same as with it")
PY

# found, bad_input (a turn threshold out of range), no_path, bad_input.
cat >"$work/cells.json" <<'JSON'
{"scenes": ["default.json", "unreachable.json"],
 "set": {"/moves/jumps": [true], "/moves/turn_threshold_deg": [45, -5]},
 "render": {"size": "64x36", "frames": "0"}}
JSON
"$root/scripts/sweep" "$work/cells.json" "$work/cells" --jobs 1 >"$work/cells.log" ||
  fail "sweep exited $? ($(cat "$work/cells.log"))"
grep -q 'sweep: 4 variant(s): 2 bad_input, 1 found, 1 no_path' "$work/cells.log" || fail "$(cat "$work/cells.log")"
python3 - "$work/cells" <<'PY' || fail "cells, results or labels wrong"
import csv, json, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"), newline="")))
assert [r["status"] for r in rows] == ["found", "bad_input", "no_path", "bad_input"], rows
measured = ["moves", "walks", "jumps", "turns", "expanded", "plan ms", "frames", "render s", "fps"]
found, bad, none, _ = rows
assert all(found[k] != "" for k in measured), found
assert found["frames"] == "1" and float(found["fps"]) > 0, found
# no_path: the search was measured, nothing else.
assert int(none["expanded"]) >= 0 and float(none["plan ms"]) >= 0, none  # measured (0 where a check ends it)
assert all(none[k] == "" for k in measured if k not in ("expanded", "plan ms")), none
for r in rows[1::2]:
    assert all(r[k] == "" for k in measured), r
keys = {"moves", "walks", "jumps", "turns", "expanded", "plan_ms", "frames", "render_s", "fps"}
results = [json.load(open(os.path.join(out, v, "result.json"))) for v in ("v0000", "v0001", "v0002", "v0003")]
assert all(r["format"] == "liondance-result/1.1" for r in results), results
assert keys <= set(results[0]), results[0]
assert not keys & set(results[1]) and not keys & set(results[3]), results[1]
assert keys & set(results[2]) == {"expanded", "plan_ms"}, results[2]
labels = open(os.path.join(out, "contact.txt"), encoding="utf-8").read().splitlines()
assert labels == ["v0000 #0 | jumps=true turn_threshold_deg=45",
                  "v0001 bad_input | jumps=true turn_threshold_deg=-5",
                  "v0002 no_path | jumps=true turn_threshold_deg=45",
                  "v0003 bad_input | jumps=true turn_threshold_deg=-5"], labels
head = open(os.path.join(out, "contact.png"), "rb").read(8)
assert head == b"\x89PNG\r\n\x1a\n"
print("empty cells, result.json without them, contact labels: as expected")
PY
# Drawn, the labels wrap at spaces and are cut to the tile's width.
python3 - "$root/scripts/sweep" <<'PY' || fail "label shortening wrong"
import importlib.machinery, importlib.util, sys
loader = importlib.machinery.SourceFileLoader("sweep", sys.argv[1])
sweep = importlib.util.module_from_spec(importlib.util.spec_from_loader("sweep", loader))
loader.exec_module(sweep)
assert sweep.short_override("/planner/weights/3=8") == "weights/3=8"
assert sweep.short_override("/poles/0/rows=9") == "poles/0/rows=9"  # not a section: kept whole
assert sweep.short_override("/render/assets/a~1b=\"x\"") == 'assets/a/b="x"'
label = sweep.tile_label("v0002", ["/planner/weights/3=8", "/moves/jumps=false"], "#0")
assert label == ["v0002 #0", "weights/3=8 jumps=false"], label
assert sweep.fit_label(label, 40) == "v0002 #0\nweights/3=8 jumps=false"
assert sweep.fit_label(label, 12) == "v0002 #0\nweights/3=8\njumps=false"
assert sweep.fit_label(["v0003 no_path", "turn_threshold_deg=45"], 10) == "v0003 no_\u2026\nturn_thre\u2026"
assert sweep.magick_text("@a%b") == "\\@a%%b"  # montage reads neither a file nor an escape
PY
echo "sweep cells: defaults overridden, unmeasured cells empty, tiles labelled"
