#!/usr/bin/env bash
# Faults a render farm meets, as a user meets them: a full disk, several
# renders into one folder, SIGTERM / SIGINT. Exit 77 (skipped) where a case
# needs what this machine cannot give (mounting a tmpfs needs root).
#   faults_test.sh LIONDANCE SCRATCH CASE
# CASE: disk_full_frames | disk_full_files | stdout_full | concurrent | sigterm | sigint | second_signal |
#       batch_sigterm | plan_sigterm
set -uo pipefail
bin=$1
scratch=$2/$3
case_name=$3
mounted=""
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2>/dev/null; }
trap cleanup EXIT
# A mount point left by a killed earlier run of this case.
mountpoint -q "$scratch/full" 2>/dev/null && umount "$scratch/full"
rm -rf "$scratch"
mkdir -p "$scratch"
quick=(--samples 1 --backend osmesa -q)
small=("${quick[@]}" --size 64x36)

fail() {
  echo "FAIL: $*"
  exit 1
}

# A 200 KiB tmpfs at DIR, or exit 77 saying why not.
tiny_disk() {
  mkdir -p "$1"
  if ! err=$(mount -t tmpfs -o size=200k tmpfs "$1" 2>&1); then
    echo "SKIP: cannot mount a 200 KiB tmpfs here (needs root): $err"
    exit 77
  fi
  mounted=$1
}

# Fills DIR's file system but for KIB KiB.
fill_but() {
  dd if=/dev/zero of="$1/filler" bs=4k 2>/dev/null
  truncate -s "-$2K" "$1/filler" || fail "cannot shrink the filler"
}

# No temporary (".NAME.tmp-HOST-PID-N.EXT") and no empty file in DIR.
no_leftovers() {
  local left
  left=$(find "$1" -name '.*.tmp-*' -o -type f -empty | head -5)
  [ -z "$left" ] || fail "left behind in $1: $left"
}

# Runs a command; sets $code and $output (stdout + stderr).
run() {
  output=$("$@" 2>&1)
  code=$?
}

# Every frame file in DIR is byte-identical to the same name in REFERENCE.
frames_complete() {
  local f n=0
  for f in "$1"/frame_*; do
    [ -e "$f" ] || continue
    cmp -s "$f" "$2/$(basename "$f")" || fail "$(basename "$f") is not the complete frame"
    n=$((n + 1))
  done
  echo "$n"
}

# Every file of REFERENCE is in DIR with the same bytes, and nothing else.
same_files() {
  diff <(cd "$1" && ls -A) <(cd "$2" && ls -A) || fail "$2 holds other files than $1"
  local f
  for f in "$1"/*; do cmp -s "$f" "$2/$(basename "$f")" || fail "$2/$(basename "$f") differs"; done
}

# Waits until DIR holds at least N frame_*.png (or the process PID is gone).
wait_for_frames() {
  for _ in $(seq 600); do
    [ "$(ls "$1" 2>/dev/null | grep -c '^frame_.*\.png$')" -ge "$2" ] && return
    kill -0 "$3" 2>/dev/null || return
    sleep 0.05
  done
}

# A render stopped by SIGNAL exits CODE, says how far it got, leaves only
# whole frames and no temporaries; --skip-existing then completes it, byte
# for byte as a render never stopped.
stopped_render() {
  local signal=$1 expected=$2
  local args=("${quick[@]}" --size 128x72 --frames 0-149 --format both --threads 2)
  "$bin" render "${args[@]}" -o "$scratch/reference" >/dev/null || fail "reference render"
  "$bin" render "${args[@]}" -o "$scratch/run" >"$scratch/out.log" 2>"$scratch/err.log" &
  local pid=$!
  wait_for_frames "$scratch/run" 6 $pid
  kill "-$signal" $pid
  wait $pid
  code=$?
  [ $code -eq "$expected" ] || fail "stopped by $signal: exit $code, not $expected: $(cat "$scratch/err.log")"
  local line n
  line=$(grep "stopped by SIG$signal after" "$scratch/err.log") || fail "no stop message: $(cat "$scratch/err.log")"
  n=$(sed -n 's/.* after \([0-9]*\) of 150 frames; rerun with --skip-existing to finish$/\1/p' <<<"$line")
  [ -n "$n" ] || fail "the stop message does not say how far: $line"
  [ "$n" -lt 150 ] || fail "the render finished before it was stopped"
  no_leftovers "$scratch/run"
  local whole
  whole=$(frames_complete "$scratch/run" "$scratch/reference")
  [ "$whole" -eq $((2 * n)) ] || fail "the message says $n frames, the folder holds $whole files (PNG + EXR)"
  run "$bin" render "${args[@]}" --skip-existing -o "$scratch/run"
  [ $code -eq 0 ] || fail "the resumed render: exit $code: $output"
  grep -q "^rendered $((150 - n)) frame(s).*; $n kept from an earlier run" <<<"$output" ||
    fail "the resumed render did not keep the $n frames: $output"
  same_files "$scratch/reference" "$scratch/run"
  echo "stopped by SIG$signal after $n of 150 frames (exit $expected); --skip-existing completed it"
}

case $case_name in
disk_full_frames)
  # PNG and EXR into a 200 KiB disk: exit 3 naming the frame and the reason,
  # the run stops at the first failed frame, what is left is whole.
  tiny_disk "$scratch/full"
  args=("${quick[@]}" --size 160x90 --threads 1)
  "$bin" render "${args[@]}" --frames 0-19 --format both --png-compression 0 --exr-compression none \
    -o "$scratch/reference" >/dev/null || fail "reference render"
  for format in png exr; do
    rm -rf "${scratch:?}/full/"*
    run "$bin" render "${args[@]}" --frames 0-19 --format $format --png-compression 0 --exr-compression none \
      -o "$scratch/full"
    [ $code -eq 3 ] || fail "$format into a full disk: exit $code: $output"
    first=$(sed -n "s|.*cannot write $scratch/full/frame_\([0-9]*\)\.$format: No space left on device$|\1|p" \
      <<<"$output")
    [ -n "$first" ] || fail "$format: the message does not name the frame and the reason: $output"
    no_leftovers "$scratch/full"
    whole=$(frames_complete "$scratch/full" "$scratch/reference")
    # One encoder: frames 0 .. first-1 are written, none after the failed one.
    [ "$whole" -eq $((10#$first)) ] || fail "$format: $whole whole frames before frame $first failed"
    [ "$whole" -lt 20 ] || fail "$format: every frame fit"
    [ ! -e "$scratch/full/frame_$first.$format" ] || fail "$format: the failed frame exists"
    echo "$format: exit 3 at frame $first, $whole whole frames before it, nothing partial"
  done
  ;;
disk_full_files)
  # The plan, the motion, the glTF binary, a --svg: each into a disk too
  # small for it (the plan, 1.3 KiB, into a full one; the SVG, 7.7 KiB, with
  # 4 KiB left; the motion, 440 KiB, and the .glb, 1.0 MiB, into 200 KiB), each
  # exit 3 naming the file and the reason, nothing left.
  tiny_disk "$scratch/full"
  "$bin" animate -o "$scratch/motion.json" >/dev/null || fail "animate"
  "$bin" plan -o "$scratch/plan.json" >/dev/null || fail "plan"
  for target in plan.json motion.json lion.glb top.svg; do
    rm -rf "${scratch:?}/full/"*
    case $target in
    plan.json) fill_but "$scratch/full" 0 ;;
    top.svg) fill_but "$scratch/full" 4 ;;
    *) : >"$scratch/full/filler" ;;
    esac
    case $target in
    plan.json) run "$bin" plan -o "$scratch/full/plan.json" ;;
    motion.json) run "$bin" animate --plan "$scratch/plan.json" -o "$scratch/full/motion.json" ;;
    lion.glb) run "$bin" animate --plan "$scratch/plan.json" -o "$scratch/m.json" --glb "$scratch/full/lion.glb" ;;
    top.svg) run "$bin" plan -o "$scratch/p.json" --svg "$scratch/full/top.svg" ;;
    esac
    [ $code -eq 3 ] || fail "$target into a full disk: exit $code: $output"
    grep -q "cannot write $scratch/full/$target: No space left on device" <<<"$output" ||
      fail "$target: the message does not name the file and the reason: $output"
    [ "$(ls -A "$scratch/full")" = filler ] || fail "$target: left $(ls -A "$scratch/full")"
    echo "$target: exit 3, nothing left"
  done
  ;;
stdout_full)
  # What goes to standard output is a write too: a full device is exit 3.
  [ -c /dev/full ] || { echo "SKIP: no /dev/full"; exit 77; }
  for command in "scene --resolved" "scene --default" "plan" "render --still ${small[*]} -o $scratch/still"; do
    # shellcheck disable=SC2086
    output=$("$bin" $command 2>&1 >/dev/full)
    code=$?
    [ $code -eq 3 ] || fail "$command >/dev/full: exit $code: $output"
    grep -q "cannot write standard output: No space left on device" <<<"$output" || fail "$command: $output"
  done
  # compare's own code for a failed write is 6.
  frame=$scratch/still/frame_0000.png
  [ -s "$frame" ] || fail "no still was rendered"
  output=$("$bin" compare "$frame" "$frame" 2>&1 >/dev/full)
  code=$?
  [ $code -eq 6 ] && grep -q "cannot write standard output: No space left on device" <<<"$output" ||
    fail "compare >/dev/full: exit $code: $output"
  echo "stdout to a full device: exit 3 (compare: 6)"
  ;;
concurrent)
  # Several renders of the same frames into one folder at once, with and
  # without --shard and --skip-existing, give the files one render gives.
  args=("${small[@]}" --frames 0-39 --format both --threads 1)
  "$bin" render "${args[@]}" -o "$scratch/one" >/dev/null || fail "one render"
  for mode in same shards skip; do
    pids=()
    for i in 0 1 2; do
      extra=()
      [ $mode = shards ] && extra=(--shard "$i/3")
      [ $mode = skip ] && extra=(--skip-existing)
      "$bin" render "${args[@]}" "${extra[@]}" -o "$scratch/$mode" >"$scratch/$mode.$i.log" 2>&1 &
      pids+=($!)
    done
    for i in 0 1 2; do
      wait "${pids[$i]}" || fail "$mode: render $i failed: $(cat "$scratch/$mode.$i.log")"
    done
    same_files "$scratch/one" "$scratch/$mode"
    no_leftovers "$scratch/$mode"
    echo "$mode: 3 renders at once give the files of one render"
  done
  ;;
sigterm) stopped_render TERM 143 ;;
sigint) stopped_render INT 130 ;;
second_signal)
  # A second signal does not wait for the frames in hand: the process exits
  # at once, still with no temporaries and only whole frames.
  args=("${quick[@]}" --size 128x72 --frames 0-149 --format both --threads 2)
  "$bin" render "${args[@]}" -o "$scratch/reference" >/dev/null || fail "reference render"
  "$bin" render "${args[@]}" -o "$scratch/run" >/dev/null 2>"$scratch/err.log" &
  pid=$!
  wait_for_frames "$scratch/run" 6 $pid
  kill -TERM $pid
  kill -TERM $pid
  wait $pid
  code=$?
  [ $code -eq 143 ] || fail "two SIGTERMs: exit $code: $(cat "$scratch/err.log")"
  grep -q "stopped by SIGTERM" "$scratch/err.log" || fail "no stop message: $(cat "$scratch/err.log")"
  no_leftovers "$scratch/run"
  whole=$(frames_complete "$scratch/run" "$scratch/reference")
  echo "two SIGTERMs: exit 143, $whole whole files, no temporaries"
  ;;
batch_sigterm)
  # batch stops its render between frames, writes no result.json for the
  # variant it was rendering, starts no other, and exits 143.
  printf '%s\n' '{"id": "a", "render": {"size": "128x72", "frames": "0-200"}}' '{"id": "b"}' >"$scratch/v.jsonl"
  "$bin" batch "$scratch/v.jsonl" "$scratch/out" >"$scratch/out.log" 2>"$scratch/err.log" &
  pid=$!
  wait_for_frames "$scratch/out/a/frames" 4 $pid
  kill -TERM $pid
  wait $pid
  code=$?
  [ $code -eq 143 ] || fail "batch: exit $code: $(cat "$scratch/err.log")"
  grep -q "stopped by SIGTERM after 0 of 2 variant(s)" "$scratch/err.log" || fail "batch: $(cat "$scratch/err.log")"
  grep -q "^a stopped by SIGTERM" "$scratch/out.log" || fail "batch: $(cat "$scratch/out.log")"
  [ ! -e "$scratch/out/a/result.json" ] || fail "a stopped variant has a result"
  [ ! -e "$scratch/out/b" ] || fail "a variant started after the stop"
  no_leftovers "$scratch/out"
  echo "batch: exit 143, the variant in hand has no result, none started after"
  ;;
plan_sigterm)
  # A short command stops at once: exit 143, nothing written. The scene is a
  # FIFO: opening it for writing returns once plan has opened it (its handlers
  # are in place by then), and plan then waits for text that never comes.
  mkfifo "$scratch/scene.json"
  "$bin" plan "$scratch/scene.json" -o "$scratch/p.json" >/dev/null 2>"$scratch/err.log" &
  pid=$!
  exec 3>"$scratch/scene.json"
  kill -TERM $pid
  wait $pid
  code=$?
  [ $code -eq 143 ] || fail "plan: exit $code: $(cat "$scratch/err.log")"
  grep -q "stopped by SIGTERM" "$scratch/err.log" || fail "plan: $(cat "$scratch/err.log")"
  exec 3>&-
  [ ! -e "$scratch/p.json" ] || fail "a plan was written"
  no_leftovers "$scratch"
  echo "plan: exit 143, nothing written"
  ;;
*) fail "unknown case $case_name" ;;
esac
