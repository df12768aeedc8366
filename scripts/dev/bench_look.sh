#!/usr/bin/env bash
# The look's cost, measured (a benchmark, not a test: it prints numbers and
# never fails on them):
#   1. the full look against itself without shadows (render.light.shadows
#      false: no sun shadow map and no lookups; fill, sky and tone map stay)
#      on the default scene at 1280x720, 4x MSAA, PNG: draw ms per frame and
#      end-to-end fps;
#   2. scenes/field80.json (6 400 poles) against the default scene, both with
#      the follow camera at the same size (640x360 unless --size): fps, CPU
#      seconds and peak RSS (/usr/bin/time -v), and their ratios.
# Runs alternate between the cases (RUNS each, medians), so that a machine
# shared with other work loads them alike; the load average is printed.
#
# With --against BIN (a liondance binary of another build, e.g. one of
# 8f2a421, before the look), its 720p draw time is measured in the same
# alternation and the full look is also given against it: issue 9's "plain
# look" was that build's (boxes, cylinders, per-pixel Lambert), so its
# "full look at most 1.5x the plain draw time" is the --against ratio.
#
#   scripts/dev/bench_look.sh [BUILD] [--runs N] [--frames N] [--size WxH] [--against BIN]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build/release
runs=3
frames=30
size=640x360
against=
while (($#)); do
  case "$1" in
    --against) against=$(realpath "$2"); shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    *) build=$1; shift ;;
  esac
done
bin="$build/cli/liondance"
[[ -x $bin ]] || { echo "bench_look: no $bin (build the liondance target)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One render; prints "fps draw_ms cpu_s rss_mib". RENDER_BIN overrides the binary.
render() {
  local scene=$1; shift
  rm -rf "$work/out"
  /usr/bin/time -v -o "$work/time" "${RENDER_BIN:-$bin}" render "$root/scenes/$scene.json" -o "$work/out" \
    --frames "0:$((frames - 1))" --quiet --timings "$@" > "$work/log" 2>&1
  local fps draw cpu rss
  fps=$(sed -n 's/.*(\([0-9.]*\) fps).*/\1/p' "$work/log")
  draw=$(sed -n 's/^per frame: draw \([0-9.]*\) ms.*/\1/p' "$work/log")
  cpu=$(awk -F': ' '/User time/ {u=$2} /System time/ {s=$2} END {printf "%.2f", u + s}' "$work/time")
  rss=$(awk -F': ' '/Maximum resident/ {printf "%.1f", $2 / 1024}' "$work/time")
  echo "$fps $draw $cpu $rss"
}

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# Column $2 (1 fps, 2 draw, 3 cpu, 4 rss) of case $1's runs, median.
col() { awk -v c="$2" '{print $c}' "$work/$1" | median; }

echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores)"
for ((i = 0; i < runs; ++i)); do
  render default --size 1280x720 --samples 4 >> "$work/full720"
  render default --size 1280x720 --samples 4 --set /render/light/shadows=false >> "$work/no-shadows720"
  if [[ -n $against ]]; then
    RENDER_BIN=$against render default --size 1280x720 --samples 4 >> "$work/against720"
  fi
  render default --size "$size" --camera follow >> "$work/default"
  render field80 --size "$size" --camera follow >> "$work/field80"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "default scene, 1280x720, 4x MSAA, PNG, $frames frames, medians of $runs"
echo "| look | draw ms | fps | CPU s | peak RSS MiB |"
echo "|---|---|---|---|---|"
for look in full no-shadows; do
  echo "| $look | $(col ${look}720 2) | $(col ${look}720 1) | $(col ${look}720 3) | $(col ${look}720 4) |"
done
awk -v f="$(col full720 2)" -v p="$(col no-shadows720 2)" 'BEGIN {printf "full / no-shadows draw time: %.2fx\n", f / p}'
if [[ -n $against ]]; then
  echo "| $against | $(col against720 2) | $(col against720 1) | $(col against720 3) | $(col against720 4) |"
  awk -v f="$(col full720 2)" -v p="$(col against720 2)" -v cf="$(col full720 3)" -v cp="$(col against720 3)" \
    'BEGIN {printf "full / --against draw time: %.2fx (CPU %.2fx)\n", f / p, cf / cp}'
fi
echo
echo "follow camera, $size, 4x MSAA, PNG, $frames frames, medians of $runs"
echo "| scene | fps | draw ms | CPU s | peak RSS MiB |"
echo "|---|---|---|---|---|"
for scene in default field80; do
  echo "| $scene | $(col $scene 1) | $(col $scene 2) | $(col $scene 3) | $(col $scene 4) |"
done
awk -v ff="$(col field80 1)" -v fd="$(col default 1)" -v cf="$(col field80 3)" -v cd="$(col default 3)" \
  -v mf="$(col field80 4)" -v md="$(col default 4)" \
  'BEGIN {printf "field80 / default: fps %.2fx, CPU %.2fx, peak RSS %.2fx\n", ff / fd, cf / cd, mf / md}'
