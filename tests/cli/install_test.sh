#!/usr/bin/env bash
# An installed liondance works on its own: install into a prefix, move the
# prefix elsewhere (so no path baked in at build or install time can help),
# then render from there with no environment pointing at any assets.
#   install_test.sh BUILD_DIR
# The scratch folder is outside the build tree, whose staged assets the
# program would otherwise find.
set -euo pipefail
build=$1
scratch=$(mktemp -d /tmp/liondance-install.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
mv "$scratch/prefix" "$scratch/moved"
bin=$scratch/moved/bin/liondance
test -x "$bin"
test -f "$scratch/moved/share/liondance/assets/pole.glb"
test -f "$scratch/moved/share/liondance/scenes/default.json"
cd /
env -u LIONDANCE_ASSETS_DIR "$bin" --version | grep -Eq '^liondance [0-9]+\.[0-9]+\.[0-9]+$'
env -u LIONDANCE_ASSETS_DIR "$bin" render "$scratch/moved/share/liondance/scenes/default.json" --still \
  --size 64x48 --samples 1 --backend osmesa -o "$scratch/frames" >"$scratch/log" 2>&1 || {
  cat "$scratch/log"
  exit 1
}
test -s "$scratch/frames/frame_0000.png" || {
  ls -la "$scratch/frames"
  cat "$scratch/log"
  exit 1
}
# Without its assets the installed program says where it looked.
rm -r "$scratch/moved/share/liondance/assets"
if env -u LIONDANCE_ASSETS_DIR "$bin" render "$scratch/moved/share/liondance/scenes/default.json" --still \
  --size 64x48 --samples 1 --backend osmesa -o "$scratch/frames2" >"$scratch/log2" 2>&1; then
  echo "rendered without its assets"
  exit 1
fi
grep -q "$scratch/moved/share/liondance/assets" "$scratch/log2" || {
  cat "$scratch/log2"
  exit 1
}
echo "installed program renders alone"
