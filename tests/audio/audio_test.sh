#!/usr/bin/env bash
# `liondance audio` as a user (and a listener) meets it. Exit 77 (skipped)
# where a case needs a tool this machine lacks (aubioonset, ffmpeg) or a
# right it does not have (mounting a tmpfs needs root).
#   audio_test.sh LIONDANCE SCRATCH CASE
# CASE: listen_default | listen_routine | listen_can_fail | deterministic | wav_format | clip_sound | disk_full
set -uo pipefail
bin=$1
scratch=$2/$3
case_name=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mounted=""
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2>/dev/null; }
trap cleanup EXIT
mountpoint -q "$scratch/full" 2>/dev/null && umount "$scratch/full"
rm -rf "$scratch"
mkdir -p "$scratch"

fail() {
  echo "FAIL: $*"
  exit 1
}
need() {
  command -v "$1" >/dev/null || {
    echo "SKIP: $1 is not installed (apt-get install $2)"
    exit 77
  }
}

# The default scene's motion (today's: no routine, tempo 0) and a routine's, by hand (1.3).
default_motion() { "$bin" animate "$root/scenes/default.json" -o "$scratch/default.motion.json" >/dev/null || fail "animate"; }
routine_motion() { python3 "$here/make_routine_motion.py" "$scratch/routine.motion.json" "$@" || fail "make_routine_motion.py"; }
drums() { "$bin" audio --motion "$1" -o "$2" >/dev/null || fail "audio --motion $1 -o $2"; }

case $case_name in
listen_default)
  need aubioonset aubio-tools
  default_motion
  drums "$scratch/default.motion.json" "$scratch/default.wav"
  python3 "$here/listen.py" "$scratch/default.wav" "$scratch/default.motion.json" || fail "the drums miss the motion"
  ;;
listen_routine)
  # Two tempi: a slow one and a fast one (a beat of 0.4 s: accents in a row).
  need aubioonset aubio-tools
  for tempo in 96 150; do
    routine_motion --tempo "$tempo"
    drums "$scratch/routine.motion.json" "$scratch/routine_$tempo.wav"
    echo "tempo $tempo:"
    python3 "$here/listen.py" "$scratch/routine_$tempo.wav" "$scratch/routine.motion.json" ||
      fail "the drums miss the routine at $tempo bpm"
  done
  ;;
listen_can_fail)
  # The check against another motion's events: it must fail.
  need aubioonset aubio-tools
  default_motion
  routine_motion
  drums "$scratch/default.motion.json" "$scratch/default.wav"
  python3 "$here/listen.py" "$scratch/default.wav" "$scratch/routine.motion.json"
  code=$?
  [ $code -eq 1 ] || fail "listen.py passed (exit $code) the default's drums against the routine's events"
  ;;
deterministic)
  default_motion
  routine_motion
  for m in default routine; do
    drums "$scratch/$m.motion.json" "$scratch/$m.a.wav"
    drums "$scratch/$m.motion.json" "$scratch/$m.b.wav"
    cmp "$scratch/$m.a.wav" "$scratch/$m.b.wav" || fail "two runs on the $m motion differ"
  done
  cmp -s "$scratch/default.a.wav" "$scratch/routine.a.wav" && fail "two motions gave the same drums"
  ;;
wav_format)
  # 48 kHz, 16-bit stereo, frame_count / fps long to the sample.
  routine_motion
  drums "$scratch/routine.motion.json" "$scratch/r.wav"
  python3 - "$scratch/r.wav" "$scratch/routine.motion.json" <<'PY' || fail "the WAV's format"
import json, sys, wave
w = wave.open(sys.argv[1])
m = json.load(open(sys.argv[2]))
want = round(m['frame_count'] / m['fps'] * 48000)
got = (w.getframerate(), w.getnchannels(), w.getsampwidth(), w.getnframes())
assert got == (48000, 2, 2, want), f'{got}, expected {(48000, 2, 2, want)}'
print(f'{sys.argv[1]}: {got[3]} frames at 48 kHz, 16-bit stereo')
PY
  ;;
clip_sound)
  # A short rendered clip muxed with its drums: ffprobe shows an AAC stream
  # as long as the video to one frame.
  need ffmpeg ffmpeg
  need ffprobe ffmpeg
  default_motion
  drums "$scratch/default.motion.json" "$scratch/default.wav"
  "$bin" render --motion "$scratch/default.motion.json" --size 64x36 --samples 1 --backend osmesa -q \
    --frames 0:44 -o "$scratch/frames" >/dev/null || fail "render"
  bash "$root/scripts/clip" "$scratch/frames" "$scratch/clip.mp4" --audio "$scratch/default.wav" --no-gif ||
    fail "clip --audio"
  probe() { ffprobe -v error -select_streams "$1" -show_entries "stream=$2" -of csv=p=0 "$scratch/clip.mp4"; }
  video=$(probe v:0 duration)
  audio=$(probe a:0 codec_name,sample_rate,channels,duration)
  echo "video: $video s; audio: $audio"
  IFS=, read -r codec rate channels length <<<"$audio"
  [ "$codec,$rate,$channels" = "aac,48000,2" ] || fail "the sound is $audio, not AAC at 48 kHz in stereo"
  python3 -c 'import sys; v, a = map(float, sys.argv[1:]); sys.exit(0 if abs(v - a) <= 1 / 30 else 1)' \
    "$video" "$length" || fail "the sound lasts $length s, the video $video s: more than a frame apart"
  # A missing sound file is usage, and leaves no clip.
  bash "$root/scripts/clip" "$scratch/frames" "$scratch/none.mp4" --audio "$scratch/nope.wav" --no-gif 2>/dev/null
  code=$?
  [ $code -eq 2 ] && [ ! -e "$scratch/none.mp4" ] || fail "--audio nope.wav gave exit $code"
  ;;
disk_full)
  # A 200 KiB tmpfs holds no 11 s of stereo: exit 3 naming the file, no
  # partial file, no temporary.
  default_motion
  mkdir -p "$scratch/full"
  if ! err=$(mount -t tmpfs -o size=200k tmpfs "$scratch/full" 2>&1); then
    echo "SKIP: cannot mount a 200 KiB tmpfs here (needs root): $err"
    exit 77
  fi
  mounted=$scratch/full
  output=$("$bin" audio --motion "$scratch/default.motion.json" -o "$scratch/full/drums.wav" 2>&1)
  code=$?
  echo "$output"
  [ $code -eq 3 ] || fail "exit $code on a full disk, expected 3"
  grep -q "cannot write $scratch/full/drums.wav: No space left on device" <<<"$output" || fail "the message"
  left=$(ls -A "$scratch/full")
  [ -z "$left" ] || fail "left behind: $left"
  ;;
*)
  echo "audio_test.sh: unknown case $case_name" >&2
  exit 2
  ;;
esac
echo "$case_name ok"
