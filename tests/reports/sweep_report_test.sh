#!/usr/bin/env bash
# scripts/sweep's report.html in a real browser: a small sweep (two keys, a
# boolean and a number, on the default scene, 64x36 frames 0-1: 4 variants,
# 2 without a path) opened in headless chromium by check_sweep_report.js:
# no console error or failed request, 4 rows, sorting by the id, measures
# with blanks (turns: 0 and 8 with jumps, none without: blanks last either
# way), a boolean (sweep order: true, false) and a number (numeric: 30 before
# 90) reorders the rows as expected, thumbnails link to frames that exist, 2
# plots; the screenshot is kept at SCREENSHOT.
#   sweep_report_test.sh PROGRAM SCENES_DIR WORKDIR SCREENSHOT
# Exit 77 (skipped) without chromium, a driver package (scripts/setup-node.sh),
# GNU parallel, ImageMagick's montage or node.
set -euo pipefail
export LIONDANCE=$1
scenes=$2
work=$3
screenshot=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
for tool in parallel montage python3 node; do
  command -v "$tool" >/dev/null || {
    echo "skipped: $tool is missing (bash scripts/setup.sh installs it)"
    exit 77
  }
done
rm -rf "$work"
mkdir -p "$work"
cp "$scenes/default.json" "$work/"
cat >"$work/sweep.json" <<'JSON'
{"scenes": ["default.json"],
 "set": {"/moves/jumps": [true, false], "/moves/turn_threshold_deg": [90, 30]},
 "render": {"size": "64x36", "frames": "0-1"}}
JSON
"$root/scripts/sweep" "$work/sweep.json" "$work/out" --jobs 2 >"$work/sweep.log" || {
  echo "FAIL: sweep exited $? ($(cat "$work/sweep.log"))"
  exit 1
}
grep -q 'report.html (2 plot(s))' "$work/sweep.log" || {
  echo "FAIL: no report with 2 plots: $(cat "$work/sweep.log")"
  exit 1
}
exec node "$root/tests/reports/check_sweep_report.js" "$work/out/report.html" --rows 4 --plots 2 \
  --screenshot "$screenshot" --sort variant --sort moves --sort "plan ms" --sort status \
  --expect turns:desc=v0001,v0000,v0002,v0003 \
  --expect /moves/jumps:desc=v0002,v0003,v0000,v0001 \
  --expect /moves/turn_threshold_deg:asc=v0001,v0003,v0000,v0002
