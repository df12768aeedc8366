#!/usr/bin/env bash
# Renders the golden frames: the default routine, planned and animated,
# frames 60, 760 and 1300 (the greeting's bows, the green in the mouth, the
# jump home) at 320x180 on OSMesa (llvmpipe, the CPU path every machine has),
# as OUT/frame_0060.png, frame_0760.png, frame_1300.png (the images
# manifest.json lists for the set "golden").
# Shared by golden_test.sh and accept.sh.
#   render_golden.sh LIONDANCE OUT
set -euo pipefail
bin=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
mkdir -p "$out"
"$bin" render "$root/scenes/default.json" --size 320x180 --samples 4 --backend osmesa --frames 60,760,1300 \
  --quiet -o "$out" >/dev/null
rm -f "$out/render.json"
