#!/usr/bin/env bash
# scripts/clip as a user runs it: an odd-sized #### sequence becomes an H.264
# yuv420p MP4 padded to even, at the asked frame rate, with moov before mdat
# (+faststart) and a GIF preview; bad input is exit 2 and leaves no clip.
#   clip_test.sh LIONDANCE SCRATCH
set -euo pipefail
bin=$1
scratch=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null || {
  echo "ffmpeg is not installed: skipped"
  exit 77
}
rm -rf "$scratch"
mkdir -p "$scratch"
"$bin" render --size 161x91 --samples 1 --frames 0:4 -o "$scratch/f/lion_###.png" >/dev/null
bash "$root/scripts/clip" "$scratch/f/lion_###.png" "$scratch/demo.mp4" --fps 24
probe=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_frames -of csv=p=0 "$scratch/demo.mp4")
[ "$probe" = "h264,162,92,yuv420p,24/1,5" ] || {
  echo "ffprobe says: $probe"
  exit 1
}
python3 - "$scratch/demo.mp4" <<'PY'
import sys
data = open(sys.argv[1], 'rb').read()
moov, mdat = data.find(b'moov'), data.find(b'mdat')
assert 0 < moov < mdat, f'moov at {moov}, mdat at {mdat}: not faststart'
PY
[ -s "$scratch/demo.gif" ] || {
  echo "no GIF preview"
  exit 1
}
# The render's recorded fps is used when --fps is not given (30 here: the default scene).
if [ -f "$scratch/f/render.json" ]; then
  bash "$root/scripts/clip" "$scratch/f/lion_###.png" "$scratch/auto.mp4" --no-gif >/dev/null
  rate=$(ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 "$scratch/auto.mp4")
  [ "$rate" = "30/1" ] || {
    echo "recorded fps not used: $rate"
    exit 1
  }
fi
# No frames: exit 2, nothing written.
set +e
bash "$root/scripts/clip" "$scratch/empty_####.png" "$scratch/none.mp4" 2>/dev/null
code=$?
set -e
[ $code -eq 2 ] && [ ! -e "$scratch/none.mp4" ] || {
  echo "no frames gave exit $code"
  exit 1
}
echo "clip ok: $probe"
