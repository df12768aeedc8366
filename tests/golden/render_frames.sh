#!/usr/bin/env bash
# Renders the golden frames: the default scene, planned and animated, frames
# 0, 60 and 120 (standing, mid-dance, later) at 320x180 on OSMesa (llvmpipe,
# the CPU path every machine has), as OUT/frame_0000.png, frame_0060.png,
# frame_0120.png. Shared by golden_test.sh and scripts/accept_golden.sh.
#   render_frames.sh LIONDANCE OUT
set -euo pipefail
bin=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
mkdir -p "$out"
"$bin" animate "$root/scenes/default.json" -o "$out/motion.json" >/dev/null
# One render per frame: --frames takes FIRST[:LAST].
for frame in 0 60 120; do
  "$bin" render "$root/scenes/default.json" --motion "$out/motion.json" --size 320x180 --samples 4 \
    --backend osmesa --frames "$frame" -o "$out" >/dev/null
done
rm "$out/motion.json"
