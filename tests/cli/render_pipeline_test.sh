#!/usr/bin/env bash
# `liondance render` in a render farm's hands, as a user runs it.
#   render_pipeline_test.sh LIONDANCE SCRATCH CASE
# CASE: shards | shard_auto | resume | progress | camera
set -euo pipefail
bin=$1
scratch=$2/$3
rm -rf "$scratch"
mkdir -p "$scratch"
small=(--size 64x36 --samples 1 --backend osmesa -q)

fail() {
  echo "FAIL: $*"
  exit 1
}

case $3 in
shards)
  # N shards into one folder write every selected frame exactly once, and the
  # same bytes as one unsharded run.
  "$bin" render "${small[@]}" --frames 0-22x2,30 -o "$scratch/whole" >/dev/null
  [ "$(ls "$scratch/whole"/*.png | wc -l)" -eq 13 ] || fail "13 frames expected"
  for n in 1 2 3 5 13 20; do
    out=$scratch/n$n
    total=0
    for ((i = 0; i < n; i++)); do
      line=$("$bin" render "${small[@]}" --frames 0-22x2,30 --shard "$i/$n" -o "$out" 2>/dev/null)
      k=$(sed -n 's/^rendered \([0-9]*\) frame.*/\1/p' <<<"$line")
      total=$((total + k))
    done
    [ "$total" -eq 13 ] || fail "$n shards drew $total frames, not 13"
    diff <(cd "$scratch/whole" && ls *.png) <(cd "$out" && ls *.png) || fail "$n shards wrote other files"
    for f in "$scratch/whole"/*.png; do cmp -s "$f" "$out/$(basename "$f")" || fail "$n shards: $(basename "$f") differs"; done
  done
  echo "shards ok"
  ;;
shard_auto)
  # --shard auto reads a Slurm array or a Kubernetes Indexed Job, and says which.
  out=$("$bin" render "${small[@]}" --frames 0-5 -o "$scratch/s" --shard auto 2>&1 >/dev/null \
    SLURM_ARRAY_TASK_ID= || true)
  grep -q "neither a Slurm job array" <<<"$out" || fail "auto without an engine: $out"
  out=$(env SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_MAX=12 SLURM_ARRAY_TASK_COUNT=3 \
    "$bin" render "${small[@]}" --frames 0-5 -o "$scratch/s" --shard auto 2>&1)
  grep -q "shard 1 of 3 (Slurm job array" <<<"$out" || fail "slurm: $out"
  [ "$(ls "$scratch/s"/*.png | tr '\n' ' ')" = "$scratch/s/frame_0001.png $scratch/s/frame_0004.png " ] ||
    fail "slurm shard 1/3 wrote $(ls "$scratch/s")"
  set +e
  out=$(env SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_STEP=2 \
    "$bin" render "${small[@]}" --frames 0-5 -o "$scratch/step" --shard auto 2>&1)
  code=$?
  set -e
  [ $code -eq 2 ] && grep -q "has a step" <<<"$out" || fail "a stepped array gave $code: $out"
  out=$(env JOB_COMPLETION_INDEX=0 LIONDANCE_SHARD_COUNT=2 \
    "$bin" render "${small[@]}" --frames 0-3 -o "$scratch/k" --shard auto 2>&1)
  grep -q "shard 0 of 2 (Kubernetes Indexed Job" <<<"$out" || fail "kubernetes: $out"
  echo "shard auto ok"
  ;;
resume)
  # A render killed with SIGKILL and started again with --skip-existing gives
  # the same sequence as one never interrupted, and clears the dead run's temporaries.
  args=(--size 160x90 --samples 4 --backend osmesa -q --frames 0-59 --format both)
  "$bin" render "${args[@]}" -o "$scratch/reference" >/dev/null
  "$bin" render "${args[@]}" --threads 1 -o "$scratch/resumed" >/dev/null &
  pid=$!
  for _ in $(seq 200); do
    [ "$(ls "$scratch/resumed" 2>/dev/null | grep -c '^frame_.*\.png$')" -ge 8 ] && break
    sleep 0.05
  done
  kill -9 $pid
  wait $pid 2>/dev/null || true
  before=$(ls "$scratch/resumed" | grep -c '^frame_.*png$' || true)
  [ "$before" -lt 60 ] || fail "the render finished before it was killed"
  # The kill left only whole frames: every frame file is the uninterrupted
  # render's, byte for byte (a cut-off write can only be a temporary).
  for f in "$scratch/resumed"/frame_*; do
    cmp -s "$f" "$scratch/reference/$(basename "$f")" || fail "the kill left $(basename "$f") incomplete"
  done
  # A temporary of this dead run (as a kill mid-write leaves one).
  touch "$scratch/resumed/.frame_0059.png.tmp-$(hostname)-$pid-99.png"
  out=$("$bin" render "${args[@]}" --skip-existing -o "$scratch/resumed" 2>&1)
  grep -q "kept from an earlier run" <<<"$out" || fail "no frames kept: $out"
  grep -q "removed .*tmp-.*left by a run that is gone" <<<"$out" || fail "stale temporary not removed: $out"
  diff <(cd "$scratch/reference" && ls) <(cd "$scratch/resumed" && ls) || fail "different files after resuming"
  for f in "$scratch/reference"/frame_*; do
    cmp -s "$f" "$scratch/resumed/$(basename "$f")" || fail "$(basename "$f") differs after resuming"
  done
  # A truncated frame is drawn again.
  head -c 100 "$scratch/reference/frame_0010.png" >"$scratch/resumed/frame_0010.png"
  out=$("$bin" render "${args[@]}" --skip-existing -o "$scratch/resumed" 2>&1)
  grep -q "^rendered 1 frame(s)" <<<"$out" || fail "a truncated frame was not redrawn: $out"
  cmp -s "$scratch/reference/frame_0010.png" "$scratch/resumed/frame_0010.png" || fail "redrawn frame differs"
  echo "resume ok: killed after $before frames"
  ;;
progress)
  # Not a terminal: plain lines (every frame with --progress-every 0); --quiet: none;
  # a terminal (script(1) gives one): a bar redrawn in place.
  "$bin" render --size 32x18 --samples 1 --backend osmesa --frames 0-4 --progress-every 0 -o "$scratch/a" \
    2>"$scratch/plain.log" >"$scratch/summary.log"
  [ "$(grep -c '^liondance: render: [0-9]*/5 frames' "$scratch/plain.log")" -eq 5 ] ||
    fail "plain progress: $(cat "$scratch/plain.log")"
  grep -q "^rendered 5 frame(s)" "$scratch/summary.log" || fail "no summary"
  "$bin" render --size 32x18 --samples 1 --backend osmesa --frames 0-4 --quiet -o "$scratch/b" \
    2>"$scratch/quiet.log" >/dev/null
  ! grep -q "frames" "$scratch/quiet.log" || fail "--quiet printed progress: $(cat "$scratch/quiet.log")"
  if command -v script >/dev/null; then
    script -qec "$bin render --size 32x18 --samples 1 --backend osmesa --frames 0-4 -o $scratch/c" \
      "$scratch/tty.log" >/dev/null
    grep -q $'\r\[#*\.*\] 5/5 frames' "$scratch/tty.log" || fail "no bar on a terminal: $(cat -v "$scratch/tty.log")"
  fi
  echo "progress ok"
  ;;
camera)
  "$bin" render "${small[@]}" --frames 40 --camera fixed -o "$scratch/fixed" >/dev/null
  "$bin" render "${small[@]}" --frames 40 --camera follow -o "$scratch/follow" >/dev/null
  ! cmp -s "$scratch/fixed/frame_0040.png" "$scratch/follow/frame_0040.png" || fail "follow looks like fixed"
  "$bin" render "${small[@]}" --frames 40 --set /render/camera/mode=follow -o "$scratch/set" >/dev/null
  cmp -s "$scratch/set/frame_0040.png" "$scratch/follow/frame_0040.png" || fail "--camera follow differs from --set"
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["fps"] == 30 and d["width"] == 64, d' \
    "$scratch/fixed/render.json" || fail "render.json"
  echo "camera ok"
  ;;
*) fail "unknown case $3" ;;
esac
