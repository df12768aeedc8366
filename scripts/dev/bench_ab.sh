#!/usr/bin/env bash
# A/B timing of two liondance binaries on the same work: a plan and a render,
# each binary run RUNS times, alternating (old, new, old, new, ...) so that
# a change in the machine's load hits both alike. Prints the median of each
# measure per binary:
#
#   plan wall / peak RSS   liondance plan scenes/competition21.json -o TMP/p.json
#   render fps / wall / CPU (user + system) / peak RSS
#                          liondance render scenes/default.json -o TMP/frames/
#                          (the scene's defaults: 1280x720, 4x MSAA, PNG level 1)
#   libs                   shared objects the process loads (LD_DEBUG=libs,
#                          counted once per binary: it does not vary), for the
#                          plan and for a one-frame render (which also opens
#                          the GL back end's libraries at run time)
#
#   scripts/dev/bench_ab.sh OLD_LIONDANCE NEW_LIONDANCE [RUNS]
#
# Wall and RSS come from /usr/bin/time -v; fps is the program's own summary
# line (frames / render time, planning and animation excluded). Environment:
# BENCH_SCENE (default scenes/default.json), BENCH_PLAN_SCENE (default
# scenes/competition21.json), BENCH_RENDER_ARGS (extra render options, e.g.
# "--frames 0:89 --backend osmesa").
set -euo pipefail
# shellcheck disable=SC2034 # old and new are read as ${!side}
old=$(realpath "${1:?usage: bench_ab.sh OLD NEW [RUNS]}")
# shellcheck disable=SC2034
new=$(realpath "${2:?usage: bench_ab.sh OLD NEW [RUNS]}")
runs=${3:-3}
root=$(cd "$(dirname "$0")/../.." && pwd)
scene=${BENCH_SCENE:-$root/scenes/default.json}
plan_scene=${BENCH_PLAN_SCENE:-$root/scenes/competition21.json}
read -r -a render_args <<<"${BENCH_RENDER_ARGS:-}"
[ -x /usr/bin/time ] || {
  echo "bench_ab: /usr/bin/time is missing (Debian package: time)" >&2
  exit 2
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# timed LABEL BIN ARGS...: runs BIN under /usr/bin/time -v, appends
# "wall_s rss_mib cpu_s" to $work/LABEL and keeps its stdout+stderr in
# $work/last.log. Wall is measured around the command in nanoseconds (time -v
# rounds to 10 ms); CPU is user + system.
timed() {
  local label=$1 start end
  shift
  start=$(date +%s%N)
  /usr/bin/time -v -o "$work/time.txt" "$@" >"$work/last.log" 2>&1 || {
    echo "bench_ab: failed: $*" >&2
    cat "$work/last.log" >&2
    exit 1
  }
  end=$(date +%s%N)
  awk -F': ' -v ns=$((end - start)) '/User time/ {cpu += $2} /System time/ {cpu += $2}
              /Maximum resident set size/ {rss = $2 / 1024}
              END {printf "%.3f %.1f %.2f\n", ns / 1e9, rss, cpu}' "$work/time.txt" >>"$work/$label"
}

# libraries BIN ARGS...: how many shared objects the process loaded.
libraries() {
  LD_DEBUG=libs "$@" 2>&1 >/dev/null | grep -E 'calling init: ' | awk '{print $NF}' | sort -u | wc -l
}

median() {  # FILE COLUMN
  sort -g -k"$2,$2" "$1" | awk -v c="$2" '{v[NR] = $c} END {print v[int((NR + 1) / 2)]}'
}

for ((r = 1; r <= runs; ++r)); do
  for side in old new; do
    bin=${!side}
    timed "$side.plan" "$bin" plan "$plan_scene" -o "$work/p.json"
    rm -rf "$work/frames"
    timed "$side.render" "$bin" render "$scene" -o "$work/frames/" "${render_args[@]}"
    fps=$(sed -nE 's/.*\(([0-9.]+) fps\).*/\1/p' "$work/last.log" | tail -1)
    [ -n "$fps" ] || {
      echo "bench_ab: no fps in the render's output:" >&2
      cat "$work/last.log" >&2
      exit 1
    }
    echo "$fps" >>"$work/$side.fps"
    echo "run $r $side: plan $(tail -1 "$work/$side.plan" | awk '{print $1 " s, " $2 " MiB"}'); render $fps fps, $(tail -1 "$work/$side.render" | awk '{print $1 " s, " $3 " s CPU, " $2 " MiB"}')" >&2
  done
done

printf '\nmedians of %d runs (render: %s %s)\n' "$runs" "$(basename "$scene")" "${render_args[*]:-}"
printf '%-6s | %11s | %12s | %9s | %10s | %13s | %12s | %14s | %11s | %s\n' binary "plan wall s" "plan RSS MiB" \
  "plan libs" "render fps" "render wall s" "render CPU s" "render RSS MiB" "render libs" path
for side in old new; do
  bin=${!side}
  plan_libs=$(libraries "$bin" plan "$plan_scene" -o "$work/p.json")
  rm -rf "$work/one"
  render_libs=$(libraries "$bin" render "$scene" -o "$work/one/" --frames 0 "${render_args[@]}")
  printf '%-6s | %11s | %12s | %9s | %10s | %13s | %12s | %14s | %11s | %s\n' "$side" \
    "$(median "$work/$side.plan" 1)" "$(median "$work/$side.plan" 2)" "$plan_libs" \
    "$(median "$work/$side.fps" 1)" "$(median "$work/$side.render" 1)" "$(median "$work/$side.render" 3)" \
    "$(median "$work/$side.render" 2)" "$render_libs" "$bin"
done
