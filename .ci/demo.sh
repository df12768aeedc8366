#!/usr/bin/env bash
# What CI shows of a change: the demo clip of the default scene at 320x180
# with its drums, its frames compared with the golden references
# (tests/reference: failing on a real difference, with heat maps and the
# HTML page golden/report/index.html, checked in headless chromium with a
# screenshot golden/report.png), the MP4, its GIF preview, the drums' WAV
# and any diff images kept in ARTIFACTS, whose path is printed at the end.
#   .ci/demo.sh LIONDANCE ARTIFACTS   (scripts/test.sh runs it after the release suite)
# The golden settings: 4x MSAA on OSMesa (llvmpipe), as tests/reference/render_golden.sh.
set -euo pipefail
bin=$(realpath "$1")
artifacts=$2
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$artifacts"
mkdir -p "$artifacts"
artifacts=$(realpath "$artifacts")
SECONDS=0
"$bin" render --size 320x180 --samples 4 --backend osmesa -o "$artifacts/frames"
# The clip's sound: the drums of the same motion (render above plans and
# animates it itself; its frames are the golden ones).
"$bin" animate -o "$artifacts/motion.json" >/dev/null
"$bin" audio --motion "$artifacts/motion.json" -o "$artifacts/drums.wav"
bash "$root/scripts/clip" "$artifacts/frames" "$artifacts/demo.mp4" --audio "$artifacts/drums.wav"
status=0
bash "$root/tests/reference/golden_test.sh" "$bin" "$artifacts/golden" "$artifacts/frames" || status=1
# The golden comparison's page (--report, from golden_test.sh) opened in the
# system chromium: one row per golden frame, no console error, no failed
# request; its screenshot is kept. Skipped (77) only without chromium or
# playwright-core (scripts/setup.sh, scripts/setup-node.sh).
if [ -f "$artifacts/golden/report/index.html" ]; then
  rows=$(/usr/bin/python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["pairs"]))' \
    "$artifacts/golden/report.json")
  page_status=0
  bash "$root/tests/reports/browser_test.sh" "$artifacts/golden/report/index.html" "$artifacts/golden/report.png" \
    --rows "$rows" || page_status=$?
  case $page_status in
  0) ;;
  77) echo "ci demo: the golden report page was not opened in a browser (skipped, see above)" ;;
  *) status=1 ;;
  esac
else
  echo "ci demo: no golden report page ($artifacts/golden/report/index.html)"
  status=1
fi
frames=$(find "$artifacts/frames" -name 'frame_*.png' | wc -l)
echo "ci demo: $frames frames, $artifacts/demo.mp4 ($(stat -c %s "$artifacts/demo.mp4") bytes), in ${SECONDS} s"
echo "ci demo artifacts: $artifacts (demo.mp4, demo.gif, drums.wav, frames/, golden/diff/," \
  "golden/report/index.html, golden/report.png)"
exit $status
