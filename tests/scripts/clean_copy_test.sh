#!/usr/bin/env bash
# Every user-facing script as a user runs it from a fresh clone: a clean copy
# of the repository (its tracked and unignored files, no build/, no out/, no
# node_modules) in a scratch folder, each script run there in a cheap real
# mode with the program this build made:
#   scripts/setup.sh --check        lists missing packages, installs nothing
#   scripts/setup-node.sh           with npm stubbed (no network): `npm ci` in each tests/*/node
#   scripts/demo.sh --configure-only, then scripts/test.sh --configure-only, then both again:
#                                   in either order build/release ends with the tests in it
#                                   (ctest -N finds them) and build/sanitize with ASan
#   LIONDANCE=BIN ../scripts/demo.sh cli/data/tiny.json, run from tests/
#                                   the demo's whole job on a tiny scene, out/demo.mp4 included
#   scripts/clip                    three frames to an MP4 in a folder not there yet
#   scripts/sweep, scripts/slurm/sweep.sbatch, scripts/slurm/submit
#                                   a two-variant plan-only sweep; the job array's one task run
#                                   as Slurm would; submit with sbatch stubbed (no cluster)
#   scripts/dev/fuzz.sh             --help, and a configure that fails (gcc, not clang) cleanly,
#                                   its log written under the build/ it creates
#   scripts/dev/regress.sh          its usage
# (demo.sh and test.sh install with apt-get and build for minutes: their
# configure step is what a cache or a fresh clone can break, and the rest of
# demo.sh runs with LIONDANCE; scripts/test.sh itself is the full suite.)
#   clean_copy_test.sh LIONDANCE WORKDIR
# Exit 77 (skipped) outside a git checkout.
set -uo pipefail
bin=$(realpath "$1")
work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1 || {
  echo "skipped: $root is not a git checkout"
  exit 77
}
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
skip() { echo "skipped: $*"; }
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
copy=$work/repo
mkdir -p "$copy"
# Tracked and untracked-but-not-ignored files as they are in the working tree
# (a file deleted there but still in the index is left out).
(cd "$root" && git ls-files -z --cached --others --exclude-standard |
  while IFS= read -r -d '' f; do [ -f "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -cf -) | tar -xf - -C "$copy" || {
  echo "FAIL: copying the repository"
  exit 1
}
[ ! -e "$copy/build" ] && [ ! -e "$copy/out" ] || {
  echo "FAIL: the copy is not clean"
  exit 1
}
cd "$copy"
log=$work/logs
mkdir -p "$log"
# run NAME EXPECTED_EXIT COMMAND...: runs it in the copy, its output in logs/NAME.log.
run() {
  local name=$1 expect=$2 code=0
  shift 2
  "$@" >"$log/$name.log" 2>&1 || code=$?
  if [ "$code" -ne "$expect" ]; then
    fail "$name: exit $code, expected $expect"
    tail -20 "$log/$name.log" | sed 's/^/  /'
    return 1
  fi
  echo "ok: $name"
}

# setup.sh: 0 with everything installed, 1 listing what is missing; never 2.
code=0
bash scripts/setup.sh --check >"$log/setup.log" 2>&1 || code=$?
case $code in
0) echo "ok: setup --check" ;;
1) grep -q '^setup: missing: ' "$log/setup.log" && echo "ok: setup --check ($(cat "$log/setup.log"))" ||
  fail "setup --check: exit 1 without the list" ;;
*) fail "setup --check: exit $code ($(cat "$log/setup.log"))" ;;
esac
run setup_bad_option 2 bash scripts/setup.sh --bogus

# setup-node.sh with a stub npm: it runs `npm ci` in every tests/*/node that has a package.json.
stubs=$work/stubs
mkdir -p "$stubs"
cat >"$stubs/npm" <<'STUB'
#!/usr/bin/env bash
echo "$PWD $*" >>"$STUB_LOG"
[ "$1" = ci ] && mkdir -p node_modules
STUB
chmod +x "$stubs/npm"
export STUB_LOG=$work/npm.calls
if run setup_node 0 env PATH="$stubs:$PATH" bash scripts/setup-node.sh; then
  for p in tests/*/node/package.json; do
    [ -e "$p" ] || continue
    grep -q "^$copy/$(dirname "$p") ci " "$STUB_LOG" || fail "setup-node: no npm ci in $(dirname "$p")"
  done
fi

# The README's two commands' configure steps, in both orders.
cache() { sed -n "s/^$2:[A-Z]*=//p" "$1/CMakeCache.txt"; }
tests_listed() { ctest --test-dir "$1" -N 2>/dev/null | sed -n 's/^Total Tests: //p'; }
check_test_cache() {
  local when=$1 n
  [ "$(cache build/release LIONDANCE_BUILD_TESTS)" = ON ] || fail "$when: build/release has no tests"
  [ "$(cache build/release LIONDANCE_SANITIZE)" = OFF ] || fail "$when: build/release is sanitized"
  [ "$(cache build/release CMAKE_BUILD_TYPE)" = Release ] || fail "$when: build/release is not Release"
  [ "$(cache build/sanitize LIONDANCE_SANITIZE)" = ON ] || fail "$when: build/sanitize is not sanitized"
  for d in build/release build/sanitize; do
    [ "$(cache $d LIONDANCE_WERROR)" = ON ] || fail "$when: $d: warnings are not errors"
    [ "$(cache $d LIONDANCE_FUZZ)" = OFF ] || fail "$when: $d builds the fuzzers"
    n=$(tests_listed $d)
    [ "${n:-0}" -gt 0 ] || fail "$when: ctest finds no test in $d"
  done
  echo "ok: $when: build/release and build/sanitize have their tests ($(tests_listed build/release) listed before building)"
}
if command -v cmake >/dev/null && command -v ctest >/dev/null; then
  run demo_configure 0 bash scripts/demo.sh --configure-only &&
    { [ "$(cache build/release LIONDANCE_BUILD_TESTS)" = OFF ] || fail "demo configure: tests on"; }
  run test_configure_after_demo 0 bash scripts/test.sh --configure-only && check_test_cache "test.sh after demo.sh"
  run demo_configure_after_test 0 bash scripts/demo.sh --configure-only &&
    { [ "$(cache build/release LIONDANCE_SANITIZE)" = OFF ] && [ "$(cache build/release CMAKE_BUILD_TYPE)" = Release ] ||
      fail "demo.sh after test.sh: build/release is not a plain Release build"; }
  run test_configure_again 0 bash scripts/test.sh --configure-only && check_test_cache "test.sh after test.sh and demo.sh"
  run test_bad_option 2 bash scripts/test.sh --bogus
  rm -rf build/release build/sanitize
else
  skip "demo.sh/test.sh configure: no cmake"
fi

# The demo's job with the built program, on a tiny scene.
if command -v ffmpeg >/dev/null; then
  if run demo_tiny 0 env LIONDANCE="$bin" bash -c "cd tests && bash ../scripts/demo.sh cli/data/tiny.json"; then
    for f in out/plan.json out/plan.svg out/motion.json out/lion.glb out/frames/frame_0000.png out/drums.wav out/demo.mp4 out/demo.gif; do
      [ -s "$f" ] || fail "demo: $f is missing or empty"
    done
  fi
  mkdir -p "$work/three"
  cp out/frames/frame_000[0-2].png "$work/three/"
  run clip 0 bash scripts/clip "$work/three" "$work/clips/three.mp4" --fps 10 --no-gif &&
    { [ -s "$work/clips/three.mp4" ] || fail "clip: no $work/clips/three.mp4"; }
  run clip_usage 2 bash scripts/clip
else
  skip "demo.sh with LIONDANCE, clip: no ffmpeg (bash scripts/setup.sh installs it)"
fi

# A two-variant plan-only sweep; the same as a job array's one task; submit with sbatch stubbed.
cp scenes/lane.json "$work/"
cat >"$work/sweep.json" <<'JSON'
{"scenes": ["lane.json"], "set": {"/moves/jumps": [true, false]}}
JSON
if command -v parallel >/dev/null; then
  run sweep 0 env LIONDANCE="$bin" scripts/sweep "$work/sweep.json" "$work/sweep" --jobs 1 &&
    { [ "$(wc -l <"$work/sweep/summary.csv")" -eq 3 ] || fail "sweep: summary.csv has not 2 rows"; }
else
  skip "sweep: no GNU parallel (bash scripts/setup.sh installs it)"
fi
run sweep_expand 0 env LIONDANCE="$bin" scripts/sweep "$work/sweep.json" "$work/array" --expand-only
run sbatch_task 0 env LIONDANCE="$bin" SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=1 \
  bash scripts/slurm/sweep.sbatch "$work/array" &&
  run sweep_summarize 0 scripts/sweep --summarize "$work/array" &&
  { [ "$(wc -l <"$work/array/summary.csv")" -eq 3 ] || fail "sweep.sbatch + --summarize: summary.csv has not 2 rows"; }
cat >"$stubs/sbatch" <<'STUB'
#!/usr/bin/env bash
echo "$*" >>"$STUB_LOG"
echo "4242"
STUB
chmod +x "$stubs/sbatch"
export STUB_LOG=$work/sbatch.calls
if run submit 0 env PATH="$stubs:$PATH" LIONDANCE="$bin" scripts/slurm/submit "$work/sweep.json" "$work/submit"; then
  grep -q -- "--array=0-0 .*scripts/slurm/sweep.sbatch $work/submit\$" "$STUB_LOG" || fail "submit: no job array: $(cat "$STUB_LOG")"
  grep -q -- "--dependency=afterany:4242 .*--summarize" "$STUB_LOG" || fail "submit: no summary job: $(cat "$STUB_LOG")"
  [ "$(wc -l <"$work/submit/variants.jsonl")" -eq 2 ] || fail "submit: variants.jsonl has not 2 lines"
fi
run submit_usage 2 scripts/slurm/submit

# Developer tools: fuzz.sh's usage, and its configure failing cleanly in the
# fresh copy (no build/ yet): the log lands in build/ and is shown.
run fuzz_help 2 bash scripts/dev/fuzz.sh --help
if command -v gcc >/dev/null && command -v g++ >/dev/null && command -v cmake >/dev/null; then
  rm -rf build
  if run fuzz_configure_fails 3 env FUZZ_CC=gcc FUZZ_CXX=g++ bash scripts/dev/fuzz.sh 1 scene; then
    grep -q 'LIONDANCE_FUZZ needs clang' "$log/fuzz_configure_fails.log" ||
      fail "fuzz.sh: the configure's own error is not shown: $(head -5 "$log/fuzz_configure_fails.log")"
    [ -s build/fuzz.configure.log ] || fail "fuzz.sh: no build/fuzz.configure.log"
  fi
  grep -q 'No such file or directory' "$log/fuzz_configure_fails.log" &&
    fail "fuzz.sh: $(grep -m1 'No such file or directory' "$log/fuzz_configure_fails.log")"
else
  skip "fuzz.sh configure: no gcc or cmake"
fi
run regress_usage 2 bash scripts/dev/regress.sh

if ((failures)); then
  echo "$failures failure(s); logs in $log, the copy in $copy"
  exit 1
fi
rm -rf "$copy"
echo "every script ran from a clean copy"
