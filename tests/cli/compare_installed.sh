#!/usr/bin/env bash
# An installed liondance finds its compare helper in the same bin/ folder.
#   compare_installed.sh BUILD_DIR IMAGES_DIR
set -euo pipefail
build=$1
images=$2
scratch=$(mktemp -d /tmp/liondance-compare-install.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
test -x "$scratch/prefix/bin/liondance-compare"
cd /
"$scratch/prefix/bin/liondance" compare "$images/a.png" "$images/same.png" | grep -q "PASS (exit 0)"
set +e
"$scratch/prefix/bin/liondance" compare "$images/a.png" "$images/spot.png" >/dev/null
code=$?
set -e
[ "$code" -eq 2 ] || { echo "exit $code for differing images, expected 2"; exit 1; }
echo "installed compare works"
