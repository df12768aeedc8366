#!/usr/bin/env bash
# Installs what is needed, builds liondance and runs every test: once as a
# release build, once more under AddressSanitizer + UndefinedBehaviorSanitizer.
# Warnings are errors in both. Run from anywhere; builds under build/.
#   scripts/test.sh [--configure-only]
# With CI=true it also fuzzes each reader for 20 s (scripts/dev/fuzz.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

case "${1:-}" in
"" | --configure-only) ;;
*)
  echo "usage: scripts/test.sh [--configure-only]" >&2
  exit 2
  ;;
esac
jobs=$(nproc)
# Every option a suite relies on is set on every run, so that a cache another
# script left (scripts/demo.sh configures build/release without the tests)
# cannot change what runs; ctest fails when it finds no test at all.
configure_suite() {
  local dir=$1
  shift
  cmake -S . -B "$dir" -DLIONDANCE_WERROR=ON -DLIONDANCE_BUILD_TESTS=ON -DLIONDANCE_FUZZ=OFF "$@"
}
release_options=(-DCMAKE_BUILD_TYPE=Release -DLIONDANCE_SANITIZE=OFF -DLIONDANCE_BUILD_BENCHMARKS=ON)
sanitize_options=(-DCMAKE_BUILD_TYPE=Debug -DLIONDANCE_SANITIZE=ON -DLIONDANCE_BUILD_BENCHMARKS=OFF)
run_suite() {
  local dir=$1
  shift
  configure_suite "$dir" "$@"
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$jobs"
}
# --configure-only: configure both suites and stop; installs, builds and
# runs nothing (tests/scripts checks it from a clean copy).
if [ "${1:-}" = --configure-only ]; then
  configure_suite build/release "${release_options[@]}"
  configure_suite build/sanitize "${sanitize_options[@]}"
  exit 0
fi

bash scripts/setup.sh
bash scripts/setup-node.sh

echo "== release build and tests"
run_suite build/release "${release_options[@]}"
echo "== the demo clip, compared with the golden frames"
bash .ci/demo.sh build/release/cli/liondance build/ci-artifacts
# The release suite's browser screenshots of the HTML reports (tests/reports)
# go with the demo's artifacts.
mkdir -p build/ci-artifacts/reports
cp build/release/tests/reports/out/*.png build/ci-artifacts/reports/ 2>/dev/null ||
  echo "(no report screenshots: the browser checks were skipped)"
echo "== sanitizer build and tests (ASan + UBSan)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$root/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite build/sanitize "${sanitize_options[@]}"
if [ "${CI:-}" = true ]; then
  # A bounded fuzzing run of every reader (scripts/dev/fuzz.sh: 20 s per target,
  # about 3 min with its build); longer runs are for people: bash scripts/dev/fuzz.sh 600.
  echo "== fuzzing the readers (libFuzzer, ASan + UBSan), 20 s per target"
  bash scripts/dev/fuzz.sh 20
fi
echo "== done: the demo clip, any golden-frame diffs and the reports' screenshots are in $root/build/ci-artifacts"
