#!/usr/bin/env bash
# Accepts the current renders as the reference images, after you have looked
# at them (a failing check leaves them, with diffs or heat maps, where
# manifest.json's "failures" says). One script for every set:
#   offscreen  the library's renders (reference_image_test.cpp): runs BUILD's
#              liondance_offscreen_gltests' Reference tests with
#              LIONDANCE_ACCEPT_REFERENCES=1, which copy each render over its reference
#   golden     the program's default-scene frames (golden_test.sh): re-renders
#              them with BUILD's liondance (render_golden.sh) and copies them over
# Usage:
#   tests/reference/accept.sh [--build BUILD_DIR] [SET...]   (default build/release, every set)
# Prints what changed (git status) and exits 1 if an image the manifest lists
# is then missing, 2 on usage.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
usage() {
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
build=$root/build/release
sets=()
while (($#)); do
  case $1 in
  --build)
    (($# >= 2)) || usage
    build=$(realpath "$2")
    shift 2
    ;;
  offscreen | golden)
    sets+=("$1")
    shift
    ;;
  *) usage ;;
  esac
done
((${#sets[@]})) || sets=(offscreen golden)

for set in "${sets[@]}"; do
  echo "== accepting $set"
  case $set in
  offscreen)
    tests=$build/tests/offscreen/liondance_offscreen_gltests
    [ -x "$tests" ] || { echo "accept: no $tests (build liondance_offscreen_gltests)" >&2; exit 2; }
    LIONDANCE_ACCEPT_REFERENCES=1 "$tests" --gtest_filter='*Reference*'
    ;;
  golden)
    bin=$build/cli/liondance
    [ -x "$bin" ] || { echo "accept: no $bin (build liondance)" >&2; exit 2; }
    scratch=$(mktemp -d /tmp/liondance-golden.XXXXXX)
    trap 'rm -rf "$scratch"' EXIT
    bash "$here/render_golden.sh" "$bin" "$scratch"
    mkdir -p "$here/golden"
    rm -f "$here/golden"/*.png
    cp "$scratch"/*.png "$here/golden/"
    rm -rf "$scratch"
    ;;
  esac
done

python3 "$here/check_manifest.py" "$here"
git -C "$root" status --short "$here"
