#!/usr/bin/env bash
# The image pairs the `compare` tests use, made with oiiotool
# (openimageio-tools) in DIR. 64x64 RGB, 8 bits; grey is 128/255.
#   make_compare_images.sh DIR
set -euo pipefail
dir=$1
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir"
grey=0.50196078  # 128/255
grey_plus_one=0.50588235  # 129/255: one step up
oiio() { oiiotool "$@" -d uint8; }
oiio --pattern constant:color=$grey,$grey,$grey 64x64 3 -o a.png
oiio --pattern constant:color=$grey,$grey,$grey 64x64 3 -o same.png
# One pixel one step brighter (1/255 in every channel).
oiio a.png --fill:color=$grey_plus_one,$grey_plus_one,$grey_plus_one 1x1+40+30 -o tiny.png
# One pixel red at (10, 20): R differs by 127/255, G and B by 128/255 (the max: G, the first).
oiio a.png --fill:color=1,0,0 1x1+10+20 -o spot.png
oiio --pattern constant:color=$grey,$grey,$grey 32x32 3 -o small.png
oiio --pattern constant:color=$grey,$grey,$grey,1 64x64 4 -o rgba.png
# Noise does not compress, so cutting the file in half cuts the pixel data.
oiio --pattern noise:type=uniform:min=0:max=1:seed=1 64x64 3 -o noise.png
head -c "$(($(stat -c %s noise.png) / 2))" noise.png > truncated.png
oiiotool --pattern constant:color=0.25,0.5,1 16x16 3 -d half -o a.exr
# Folders: A against a copy (all pass), against B (one frame differs, one missing).
mkdir -p A A_copy B empty
for f in frame_0000 frame_0001 frame_0002; do cp a.png A/$f.png; cp a.png A_copy/$f.png; done
cp a.exr A/frame_0000.exr
cp a.exr A_copy/frame_0000.exr
cp a.png B/frame_0000.png
cp spot.png B/frame_0001.png
cp a.exr B/frame_0000.exr
# Patterns with different names: lion_#### against shot_#### (frame 1 differs).
mkdir -p P Q
cp a.png P/lion_0000.png
cp a.png P/lion_0001.png
cp a.png Q/shot_0000.png
cp spot.png Q/shot_0001.png
