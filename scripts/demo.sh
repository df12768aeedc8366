#!/usr/bin/env bash
# Installs what is needed, builds liondance and runs the main job on the
# default scene (scenes/default.json). Outputs go to out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash scripts/setup.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DLIONDANCE_BUILD_TESTS=OFF
cmake --build build/release -j "$(nproc)" --target liondance
bin=build/release/cli/liondance
mkdir -p out
"$bin" plan scenes/default.json -o out/plan.json --svg out/plan.svg
"$bin" plan scenes/default.json
