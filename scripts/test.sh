#!/usr/bin/env bash
# Installs what is needed, builds liondance and runs every test: once as a
# release build, once more under AddressSanitizer + UndefinedBehaviorSanitizer.
# Warnings are errors in both. Run from anywhere; builds under build/.
# With CI=true it also fuzzes each reader for 20 s (scripts/fuzz.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash scripts/setup.sh
bash scripts/setup-node.sh

jobs=$(nproc)
run_suite() {
  local dir=$1
  shift
  cmake -S . -B "$dir" -DLIONDANCE_WERROR=ON "$@"
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs"
}

echo "== release build and tests"
run_suite build/release -DCMAKE_BUILD_TYPE=Release
echo "== the demo clip, compared with the golden frames"
bash scripts/ci_demo.sh build/release/cli/liondance build/ci-artifacts
echo "== sanitizer build and tests (ASan + UBSan)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$root/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite build/sanitize -DCMAKE_BUILD_TYPE=Debug -DLIONDANCE_SANITIZE=ON -DLIONDANCE_BUILD_BENCHMARKS=OFF
if [ "${CI:-}" = true ]; then
  # A bounded fuzzing run of every reader (scripts/fuzz.sh: 20 s per target,
  # about 3 min with its build); longer runs are for people: bash scripts/fuzz.sh 600.
  echo "== fuzzing the readers (libFuzzer, ASan + UBSan), 20 s per target"
  bash scripts/fuzz.sh 20
fi
echo "== done: the demo clip and any golden-frame diffs are in $root/build/ci-artifacts"
