#!/usr/bin/env bash
# Installs what is needed, builds liondance and runs the whole job on the
# default scene (scenes/default.json): plan, animate, render, and its drums.
# Outputs go to out/: plan.json, plan.svg, motion.json, lion.glb,
# frames/frame_0000.png ..., drums.wav and the clip out/demo.mp4 with the
# drums as its sound (and a GIF preview, out/demo.gif).
#   scripts/demo.sh [SCENE]
#   scripts/demo.sh --configure-only    configure build/release and stop (no
#                                       install, no build: tests/scripts checks it)
# LIONDANCE=BIN runs the job with that program instead, installing and
# building nothing (tests/scripts runs it so on a tiny scene from a clean copy).
# Run from anywhere; out/ and build/ are the repository's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

configure_only=0
if [ "${1:-}" = --configure-only ]; then
  configure_only=1
  shift
fi
# SCENE is relative to where the script was started; the default, to the repository.
scene=$(realpath "${1:-$root/scenes/default.json}")
cd "$root"
if [ -n "${LIONDANCE:-}" ] && ((!configure_only)); then
  bin=$(realpath "$LIONDANCE")
else
  ((configure_only)) || bash scripts/setup.sh
  # Every option the demo relies on is set, whatever a cache scripts/test.sh
  # left in build/release holds; the tests are not needed to run the demo.
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DLIONDANCE_SANITIZE=OFF -DLIONDANCE_FUZZ=OFF \
    -DLIONDANCE_BUILD_TESTS=OFF -DLIONDANCE_BUILD_BENCHMARKS=OFF
  ((configure_only)) && exit 0
  cmake --build build/release -j "$(nproc)" --target liondance
  bin=build/release/cli/liondance
fi
mkdir -p out/frames
"$bin" plan "$scene"
"$bin" plan "$scene" -o out/plan.json --svg out/plan.svg
"$bin" animate "$scene" --plan out/plan.json -o out/motion.json --glb out/lion.glb
"$bin" render "$scene" --motion out/motion.json -o out/frames
"$bin" audio "$scene" --motion out/motion.json -o out/drums.wav
bash scripts/clip out/frames out/demo.mp4 --audio out/drums.wav
echo "demo: out/plan.json out/plan.svg out/motion.json out/lion.glb out/frames/ out/drums.wav out/demo.mp4 out/demo.gif"
