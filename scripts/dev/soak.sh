#!/usr/bin/env bash
# The soak: one `liondance render` process draws FRAMES frames (10 000) at
# 320x180 while its resident memory (VmRSS of /proc/PID/status) is sampled
# every EVERY seconds into OUTDIR/rss.csv; the summary says whether memory
# stayed flat. A benchmark, not a test: CI does not run it.
#   scripts/dev/soak.sh [FRAMES] [OUTDIR] [EVERY]
# Defaults: 10000 build/soak 5 (the repository's build/, wherever it runs
# from). LIONDANCE (default build/release/cli/liondance)
# is the program. The frames go to OUTDIR/frames (about 30 KB each) and are
# removed at the end unless KEEP_FRAMES=1. Stopping the script (Ctrl-C,
# SIGTERM) stops the render the same way; the summary covers what was drawn.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
frames=${1:-10000}
out=${2:-$root/build/soak}
every=${3:-5}
bin=${LIONDANCE:-$root/build/release/cli/liondance}
[ -x "$bin" ] || { echo "soak: no program at $bin (build it, or set LIONDANCE)" >&2; exit 2; }
mkdir -p "$out"
rm -rf "$out/frames"

# The default dance is 306 frames at 30 fps; at 240 fps with every phase
# slowed down it is long enough for one process to draw FRAMES frames of it.
motion=$out/motion.json
slow=(--set /animation/fps=240 --set /animation/walk_phase_duration=1.6 --set /animation/walk_foot_speed=0.25
  --set /animation/turn_duration=3 --set /animation/jump_crouch_duration=1.5
  --set /animation/jump_landing_duration=1.5 --set /animation/jump_recovery_duration=2
  --set /animation/hold_start=2 --set /animation/hold_end=2)
"$bin" animate "${slow[@]}" -o "$motion" >/dev/null
available=$(sed -n 's/^  "frame_count": \([0-9]*\),*$/\1/p' "$motion" | head -1)
if [ -z "$available" ]; then
  available=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["frames"]))' "$motion")
fi
[ "$available" -ge "$frames" ] || { echo "soak: the motion has $available frames, fewer than $frames" >&2; exit 2; }

csv=$out/rss.csv
echo "seconds,frames,rss_kib" >"$csv"
start=$(date +%s.%N)
"$bin" render --motion "$motion" --size 320x180 --frames "0-$((frames - 1))" --backend osmesa -q \
  -o "$out/frames" >"$out/render.log" 2>&1 &
pid=$!
trap 'kill -TERM $pid 2>/dev/null || true' INT TERM
sample() {
  local rss
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || return 0
  [ -n "$rss" ] || return 0
  local drawn=0
  [ -d "$out/frames" ] && drawn=$(find "$out/frames" -maxdepth 1 -name 'frame_*.png' | wc -l)
  echo "$(awk -v s="$start" -v n="$(date +%s.%N)" 'BEGIN {printf "%.1f", n - s}'),$drawn,$rss" >>"$csv"
}
while kill -0 $pid 2>/dev/null; do
  sample
  sleep "$every" || true
done
set +e
wait $pid
code=$?
set -e
cat "$out/render.log"
[ "${KEEP_FRAMES:-0}" = 1 ] || rm -rf "$out/frames"

# The summary: RSS once warm (the first sample past 10 % of the frames)
# against the last and the highest; flat when the growth after warming up is
# under 2 % (or 2 MiB) of the warm value.
awk -F, -v total="$frames" -v code="$code" '
  NR == 1 { next }
  { n++; t[n] = $1; f[n] = $2; r[n] = $3; if ($3 > peak) peak = $3 }
  END {
    if (n == 0) { print "soak: no samples"; exit 1 }
    warm = n
    for (i = 1; i <= n; i++) if (f[i] >= total / 10) { warm = i; break }
    growth = r[n] - r[warm]
    limit = r[warm] * 0.02 > 2048 ? r[warm] * 0.02 : 2048
    printf "soak: %d of %d frames at 320x180 in %.0f s (%.1f fps), render exit %d, %d RSS samples\n",
           f[n], total, t[n], (t[n] > 0 ? f[n] / t[n] : 0), code, n
    printf "soak: RSS %.1f MiB at the first sample, %.1f MiB once warm (frame %d), %.1f MiB at the end (frame %d), peak %.1f MiB\n",
           r[1] / 1024, r[warm] / 1024, f[warm], r[n] / 1024, f[n], peak / 1024
    per = f[n] > f[warm] ? growth / (f[n] - f[warm]) * 1000 : 0
    printf "soak: growth after warming up %+.2f MiB (%+.1f KiB per 1000 frames): %s\n",
           growth / 1024, per, (growth <= limit ? "FLAT" : "GROWING")
    # Ten rows for the README: frames and RSS at evenly spaced samples.
    printf "soak: frames/RSS MiB:"
    for (k = 0; k <= 9; k++) { i = 1 + int(k * (n - 1) / 9); printf " %d/%.1f", f[i], r[i] / 1024 }
    printf "\n"
    exit (growth <= limit ? 0 : 1)
  }' "$csv"
