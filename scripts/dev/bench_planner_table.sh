#!/usr/bin/env bash
# Prints the README's table of planner benchmarks (bench_planner) as
# markdown: case, search, moves, expanded, CPU time and the planner's peak
# heap, one row per benchmark that FILTER selects. Every case checks before
# timing that it finds what it measures, so the moves are the plan's.
#
#   scripts/dev/bench_planner_table.sh [BUILD] [FILTER] [MIN_TIME]
#
# BUILD defaults to build/release, FILTER to BM_SquareFieldWalksOnly (the
# walk-only figures under "Which search"; '.' for every case), MIN_TIME to
# 0.5 (seconds per case, as bench_planner's --benchmark_min_time). Paste the
# output over the table in README.md; say which machine and load.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/release}
filter=${2:-BM_SquareFieldWalksOnly}
min_time=${3:-0.5}
bench=$build/tests/bench/planner/bench_planner
[ -x "$bench" ] || {
  echo "bench_planner_table: $bench is not an executable (build the bench_planner target first)" >&2
  exit 2
}
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$bench" --benchmark_filter="$filter" --benchmark_min_time="$min_time" --benchmark_format=json >"$json"
python3 - "$json" <<'PY'
import json, re, sys

runs = json.load(open(sys.argv[1]))["benchmarks"]
searches = {"0": "best_first", "1": "fewest_moves"}
print("| case | search | moves | expanded | CPU | peak heap |")
print("|---|---|---|---|---|---|")
for run in runs:
    if run.get("run_type") == "aggregate":
        continue
    name = run["name"]
    args = dict(re.findall(r"/(\w+):(\d+)", name))
    if name.startswith("BM_SquareFieldWalksOnly"):
        case = f"{args['side']} × {args['side']} field, walks only"
        eps = int(args.get("epsilon_x10", "10"))
        if eps != 10:
            case += f", ε {eps / 10:g}"
    elif name.startswith("BM_SquareField"):
        case = f"{args['side']} × {args['side']} field, corner to corner"
    elif name.startswith("BM_SceneFile"):
        case = f"`{name.split('/')[1]}.json`"
    else:
        case = name
    search = searches.get(args.get("search", ""), "—")
    if run.get("error_occurred"):
        print(f"| {case} | {search} | error: {run.get('error_message', '')} | | | |")
        continue
    unit = run["time_unit"]
    cpu = run["cpu_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]
    cpu_text = f"{cpu / 1000:.2f} s" if cpu >= 1000 else f"{cpu:.3g} ms"
    moves = int(run["moves"]) if "moves" in run else "—"
    expanded = f"{int(run['expanded']):,}".replace(",", " ") if "expanded" in run else "—"
    peak = f"{run['peak_MiB']:.2f} MiB" if "peak_MiB" in run else "—"
    print(f"| {case} | {search} | {moves} | {expanded} | {cpu_text} | {peak} |")
PY
