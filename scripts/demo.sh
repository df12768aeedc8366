#!/usr/bin/env bash
# Installs what is needed, builds liondance and runs the whole job on the
# default scene (scenes/default.json): plan, animate, render. Outputs go to
# out/: plan.json, plan.svg, motion.json, lion.glb, frames/frame_0000.png ...
# and the clip out/demo.mp4 (with a GIF preview, out/demo.gif).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash scripts/setup.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DLIONDANCE_BUILD_TESTS=OFF
cmake --build build/release -j "$(nproc)" --target liondance
bin=build/release/cli/liondance
scene=${1:-scenes/default.json}
mkdir -p out/frames
"$bin" plan "$scene"
"$bin" plan "$scene" -o out/plan.json --svg out/plan.svg
"$bin" animate "$scene" --plan out/plan.json -o out/motion.json --glb out/lion.glb
"$bin" render "$scene" --motion out/motion.json -o out/frames
bash scripts/clip out/frames out/demo.mp4
echo "demo: out/plan.json out/plan.svg out/motion.json out/lion.glb out/frames/ out/demo.mp4 out/demo.gif"
