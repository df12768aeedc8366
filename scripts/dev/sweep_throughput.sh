#!/usr/bin/env bash
# Prints the README's sweep throughput table (under "Sweeps") as markdown:
# tests/cli/data/sweep_1000.json (1 000 plan-only variants) through
# scripts/sweep in 8 and in 20 batches under GNU parallel -j 2, as one
# `liondance batch` process, and as one `liondance plan --set ...` process
# per variant for the first PER_PROCESS variants under parallel -j 2. Each
# row is the best of RUNS wall times (a burst of load only adds).
#
#   scripts/dev/sweep_throughput.sh [LIONDANCE] [RUNS] [PER_PROCESS]
#
# LIONDANCE defaults to build/release/cli/liondance, RUNS to 3, PER_PROCESS
# to 200. Needs GNU parallel and python3 (scripts/setup.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
liondance=$(realpath "${1:-$root/build/release/cli/liondance}")
runs=${2:-3}
per_process=${3:-200}
[ -x "$liondance" ] || {
  echo "sweep_throughput: $liondance is not an executable (build the liondance target first)" >&2
  exit 2
}
command -v parallel >/dev/null || {
  echo "sweep_throughput: GNU parallel is missing (bash scripts/setup.sh installs it)" >&2
  exit 2
}
export LIONDANCE=$liondance
sweep_file=$root/tests/cli/data/sweep_1000.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The best wall time of RUNS runs of "$@", in seconds (3 decimals); OUT is removed before each.
best() {
  local best_s="" start end s
  for _ in $(seq 1 "$runs"); do
    rm -rf "$work/out"
    start=$(date +%s.%N)
    "$@" >"$work/log" 2>&1 || {
      echo "sweep_throughput: '$*' failed: $(tail -3 "$work/log")" >&2
      exit 1
    }
    end=$(date +%s.%N)
    s=$(python3 -c "print(f'{$end - $start:.3f}')")
    if [ -z "$best_s" ] || python3 -c "import sys; sys.exit(0 if $s < $best_s else 1)"; then best_s=$s; fi
  done
  echo "$best_s"
}

# The variants once, for the batch and per-process rows.
"$root/scripts/sweep" "$sweep_file" "$work/variants" --expand-only >/dev/null
cp "$work/variants/variants.jsonl" "$work/variants.jsonl"
count=$(wc -l <"$work/variants.jsonl")

eight=$(best "$root/scripts/sweep" "$sweep_file" "$work/out" --jobs 2)
twenty=$(best "$root/scripts/sweep" "$sweep_file" "$work/out" --jobs 2 --batch 50)
one=$(best "$liondance" batch "$work/variants.jsonl" "$work/out")
head -n "$per_process" "$work/variants.jsonl" | python3 -c '
import json, shlex, sys
for line in sys.stdin:
    v = json.loads(line)
    words = [sys.argv[1], "plan", v["scene"]] + [a for s in v["set"] for a in ("--set", s)]
    print(" ".join(shlex.quote(w) for w in words) + " >/dev/null")
' "$liondance" >"$work/commands"
each=$(best parallel -j 2 :::: "$work/commands")

echo "| run | wall (best of $runs) |"
echo "|---|---|"
echo "| \`scripts/sweep tests/cli/data/sweep_1000.json OUT\` (8 batches of 125, \`-j 2\`) | $eight s |"
echo "| the same, \`--batch 50\` (20 batches) | $twenty s |"
echo "| one batch of all $count in one process (\`liondance batch\`, no parallel) | $one s |"
echo "| one \`liondance plan --set …\` process per variant under \`parallel -j 2\`, the first $per_process | $each s |"
