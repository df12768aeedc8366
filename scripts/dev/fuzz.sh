#!/usr/bin/env bash
# Fuzzes the readers with libFuzzer under ASan + UBSan: builds tests/fuzz
# (clang, -DLIONDANCE_FUZZ=ON) in build/fuzz, seeds each target's corpus
# (scripts/dev/fuzz_corpus.sh), runs each target for SECONDS, prints one line per
# target (runs, crashes) and exits 1 on any crash, leaving the input under
# build/fuzz/artifacts/TARGET/. A crash becomes a regression test: fix the
# reader, copy the input to tests/fuzz/regressions/TARGET/ (ctest replays it:
# fuzz.Regressions).
#   scripts/dev/fuzz.sh SECONDS [TARGET...]   (targets: scene plan motion model frame_spec)
# The corpora in build/fuzz/corpus/ grow from run to run.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
usage() {
  echo "usage: scripts/dev/fuzz.sh SECONDS [TARGET...]   (targets: scene plan motion model frame_spec)" >&2
  exit 2
}
case "${1:-}" in
"" | -h | --help) usage ;;
esac
[[ $1 =~ ^[0-9]+$ ]] || usage
seconds=$1
shift
targets=("$@")
((${#targets[@]})) || targets=(scene plan motion model frame_spec)
build=build/fuzz
cc=${FUZZ_CC:-clang}
cxx=${FUZZ_CXX:-clang++}
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

# The logs sit beside build/fuzz, in build/, which a fresh clone does not have yet.
mkdir -p "$(dirname "$build")"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  -DLIONDANCE_FUZZ=ON -DLIONDANCE_BUILD_TESTS=OFF -DLIONDANCE_BUILD_BENCHMARKS=OFF -DLIONDANCE_WERROR=ON \
  "${launcher[@]}" >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 3; }
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >"$build.build.log" 2>&1 ||
  { tail -50 "$build.build.log"; exit 3; }

bash scripts/dev/fuzz_corpus.sh "$build/seeds" "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t artifacts=$build/artifacts/$t log=$build/logs/$t.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  dict=()
  [ -s "$build/seeds/$t.dict" ] && dict=(-dict="$build/seeds/$t.dict")
  # -timeout: an input that takes 30 s is a finding (a reader must not hang);
  # -rss_limit_mb: so must one that needs 2 GiB.
  rc=0
  "$build/tests/fuzz/fuzz_$t" "$corpus" "$build/seeds/$t" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=30 -rss_limit_mb=2048 -max_len=262144 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  crashes=$(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' -o -name 'deadly-*' \) | wc -l)
  if ((rc != 0)) && ((crashes == 0)); then crashes="?(exit $rc)"; fi
  echo "fuzz $t: ${runs:-?} runs in ${seconds} s, $crashes crashes, corpus $(find "$corpus" -type f | wc -l) inputs"
  if [ "$crashes" != 0 ]; then
    status=1
    grep -m1 -E 'ERROR|runtime error|deadly|Timeout|out-of-memory|accepted, but' "$log" | sed 's/^/  /' || true
    find "$artifacts" -maxdepth 1 -type f | sed 's/^/  input: /'
    echo "  log: $log"
  fi
done
exit $status
