#!/usr/bin/env bash
# What CI shows of a change: the demo clip of the default scene at 320x180,
# its frames compared with the golden references (tests/reference: failing on a
# real difference, with heat maps), the MP4, its GIF preview and any diff
# images kept in ARTIFACTS, whose path is printed at the end.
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
bash "$root/scripts/clip" "$artifacts/frames" "$artifacts/demo.mp4"
status=0
bash "$root/tests/reference/golden_test.sh" "$bin" "$artifacts/golden" "$artifacts/frames" || status=1
frames=$(find "$artifacts/frames" -name 'frame_*.png' | wc -l)
echo "ci demo: $frames frames, $artifacts/demo.mp4 ($(stat -c %s "$artifacts/demo.mp4") bytes), in ${SECONDS} s"
echo "ci demo artifacts: $artifacts (demo.mp4, demo.gif, frames/, golden/diff/)"
exit $status
