#!/usr/bin/env bash
# The GPU check, as one prepared script for a machine with an NVIDIA GPU (or
# any hardware EGL device): lists the EGL devices, runs the GPU test, renders
# the default scene on the EGL device and times it next to llvmpipe.
# Usage: tests/offscreen/gpu_check.sh BUILD_DIR [OUT_DIR]
# BUILD_DIR is a release build of this tree (it must hold
# tests/offscreen/liondance_offscreen_gltests, cli/liondance and
# tests/bench/offscreen/bench_offscreen). Writes a log and frames to OUT_DIR.
set -uo pipefail
build=${1:?usage: gpu_check.sh BUILD_DIR [OUT_DIR]}
out=${2:-${OUT:-/tmp/liondance_gpu_check}}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
exec > >(tee "$out/gpu_check.log") 2>&1
echo "== machine"; nvidia-smi -L 2>/dev/null || echo "no nvidia-smi"
echo "== GPU test (skips with a reason when EGL lists no hardware device)"
"$build/tests/offscreen/liondance_offscreen_gltests" --gtest_filter='ContextGpu.*:ContextEglDevice.*:ContextAuto.*'
echo "== auto back end, one frame"
"$build/cli/liondance" render "$root/scenes/default.json" --size 1280x720 --frames 100 -o "$out/auto"
echo "== EGL device vs llvmpipe, 120 frames at 1280x720, PNG"
"$build/cli/liondance" render "$root/scenes/default.json" --size 1280x720 --frames 0:119 --backend egl \
  --timings -o "$out/gpu"
LIONDANCE_EGL_DEVICE= "$build/cli/liondance" render "$root/scenes/default.json" --size 1280x720 --frames 0:119 \
  --backend osmesa --timings -o "$out/osmesa"
echo "== GPU vs llvmpipe pixels (expected to differ a little: rasterisation rules, MSAA positions)"
idiff -fail 0.05 -failpercent 1 "$out/gpu/frame_0100.png" "$out/osmesa/frame_0100.png" || true
