#!/usr/bin/env bash
# Accepts the current renders as the offscreen reference images (the tiny
# still, the sliding lion, and the demo through the side, front and top
# presets: every test whose name has "Reference"), after you
# have looked at them (a failing run leaves them, with diffs, under
# BUILD/tests/offscreen/offscreen_reference_failures/). Usage:
#   tests/offscreen/accept_references.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/release}
LIONDANCE_ACCEPT_REFERENCES=1 "$build/tests/offscreen/liondance_offscreen_gltests" --gtest_filter='*Reference*'
git -C "$root" status --short tests/offscreen/reference
