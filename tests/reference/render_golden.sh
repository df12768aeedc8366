#!/usr/bin/env bash
# Renders the golden frames: the default scene, planned and animated, frames
# 0, 60 and 120 (standing, mid-dance, later) at 320x180 on OSMesa (llvmpipe,
# the CPU path every machine has), as OUT/frame_0000.png, frame_0060.png,
# frame_0120.png (the images manifest.json lists for the set "golden").
# Shared by golden_test.sh and accept.sh.
#   render_golden.sh LIONDANCE OUT
set -euo pipefail
bin=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
mkdir -p "$out"
"$bin" render "$root/scenes/default.json" --size 320x180 --samples 4 --backend osmesa --frames 0,60,120 \
  --quiet -o "$out" >/dev/null
rm -f "$out/render.json"
