#!/usr/bin/env bash
# Prints the README's table of both searches (planner.search: best_first,
# fewest_moves) on every shipped scene, as markdown: status, moves, walks,
# jumps, turns, expansions and milliseconds (the best of RUNS runs of the
# search itself, stats.seconds with --timings; the rest is deterministic).
#
#   scripts/dev/search_table.sh [LIONDANCE] [RUNS]
#
# LIONDANCE defaults to build/release/cli/liondance, RUNS to 3. Re-run it
# whenever the planning rules or the scenes change, and paste its output
# over the table under "Which search" in README.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
liondance=$(realpath "${1:-$root/build/release/cli/liondance}")
runs=${2:-3}
[ -x "$liondance" ] || {
  echo "search_table: $liondance is not an executable (build the liondance target first)" >&2
  exit 2
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| scene | search | status | moves | walks | jumps | turns | expanded | ms |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  [ "$name" = scene.schema ] && continue
  for search in best_first fewest_moves; do
    for run in $(seq 1 "$runs"); do
      # Exit 1 (no path, gave up) still writes the plan.
      "$liondance" plan "$scene" --search "$search" --timings -o "$work/$run.json" 2>/dev/null || [ $? -eq 1 ]
    done
    python3 - "$name" "$search" "$work" "$runs" <<'EOF'
import json, sys
name, search, work, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
plans = [json.load(open(f"{work}/{k}.json")) for k in range(1, runs + 1)]
p = plans[0]
moves = p["moves"]
walks = sum(m["type"] == "walk" for m in moves)
turns = sum(bool(m["turn"]) for m in moves)
ms = min(q["stats"]["seconds"] for q in plans) * 1e3
found = p["status"] == "found"
cell = lambda v: str(v) if found else "—"
print(f"| `{name}` | {search} | {p['status']} | {cell(len(moves))} | {cell(walks)} | {cell(len(moves) - walks)} "
      f"| {cell(turns)} | {p['stats']['expanded']} | {ms:.1f} |")
EOF
  done
done
