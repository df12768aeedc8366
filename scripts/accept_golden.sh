#!/usr/bin/env bash
# Accepts the current renders as the golden frames, after you have looked at
# them (a failing golden test leaves them, with heat maps, under
# BUILD/tests/cli/out/golden/). Re-renders with BUILD's liondance and copies
# the frames over tests/golden/reference/. Usage:
#   scripts/accept_golden.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
scratch=$(mktemp -d /tmp/liondance-golden.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
bash "$root/tests/golden/render_frames.sh" "$build/cli/liondance" "$scratch/frames"
mkdir -p "$root/tests/golden/reference"
rm -f "$root/tests/golden/reference"/*.png
cp "$scratch/frames"/*.png "$root/tests/golden/reference/"
ls "$root/tests/golden/reference"
git -C "$root" status --short tests/golden/reference
