#!/usr/bin/env bash
# `liondance batch` as a sweep runs it: a small variants file (good variants,
# a bad override that becomes that variant's bad_input while the batch goes
# on, a no_path, a render of a frame selection), --only, --shard I/N covering
# every variant exactly once, --shard auto from a Slurm array's environment,
# and byte-identical plans on a rerun.
#   batch_test.sh PROGRAM DATA_DIR WORKDIR
set -euo pipefail
bin=$1
variants=$2/batch.jsonl
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAIL: $*"
  exit 1
}

"$bin" batch "$variants" "$work/all" >"$work/all.log" || fail "batch exited $? ($(cat "$work/all.log"))"
grep -q '^batch: 7 of 7 variant(s), 2 bad_input, 4 found, 1 no_path$' "$work/all.log" || fail "tally: $(tail -1 "$work/all.log")"
python3 - "$work/all" <<'PY' || fail "results are wrong"
import json, os, sys
out = sys.argv[1]
want = {"v0": "found", "v1": "found", "v2": "bad_input", "v3": "no_path", "v4": "found", "v5": "bad_input",
        "v6": "found"}
for vid, status in want.items():
    r = json.load(open(os.path.join(out, vid, "result.json")))
    assert r["id"] == vid and r["status"] == status, (vid, r)
    assert r["format"] == "liondance-result/1.1", r
    # Only what was measured: the moves of a found plan, the search of a
    # planned one, the frames of a rendered one; nothing for bad_input.
    rendered = vid == "v4"
    measured = {"found": ["moves", "walks", "jumps", "turns", "expanded", "plan_ms"],
                "no_path": ["expanded", "plan_ms"], "bad_input": ["expanded", "plan_ms"] if vid == "v5" else []}
    keys = ["scene", "overrides"] + measured[status] + (["frames", "render_s", "fps"] if rendered else [])
    for k in keys:
        assert k in r, (vid, k)
    for k in {"moves", "walks", "jumps", "turns", "expanded", "plan_ms", "frames", "render_s", "fps"} - set(keys):
        assert k not in r, (vid, k, r)
    if status == "found":
        assert r["moves"] == r["walks"] + r["jumps"], r
    assert os.path.exists(os.path.join(out, vid, "plan.json")) == (vid not in ("v2",)), vid
r = json.load(open(os.path.join(out, "v2", "result.json")))
assert "/dancer/leg_lenght: unknown key" in r["message"], r
assert r["overrides"] == ["/dancer/leg_lenght=1"], r
r = json.load(open(os.path.join(out, "v5", "result.json")))
assert "batch.jsonl:6: /render/size: width must be 16..8192" in r["message"], r
r = json.load(open(os.path.join(out, "v4", "result.json")))
assert r["frames"] == 3 and r["fps"] > 0, r
assert sorted(os.listdir(os.path.join(out, "v4", "frames"))) == ["frame_0000.png", "frame_0010.png",
                                                                 "frame_0020.png", "render.json"], r
assert json.load(open(os.path.join(out, "v4", "frames", "render.json")))["fps"] == 30
for f in [f for f in os.listdir(os.path.join(out, "v4", "frames")) if f.endswith(".png")]:
    head = open(os.path.join(out, "v4", "frames", f), "rb").read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[16:24] == (64).to_bytes(4, "big") + (36).to_bytes(4, "big")
plan = json.load(open(os.path.join(out, "v6", "plan.json")))
assert plan["overrides"] == ["/moves/jumps=false", "/moves/jumps=true"], plan["overrides"]
PY

# --only: just those, in file order.
"$bin" batch "$variants" "$work/only" --only v3,v0 --only v6 >"$work/only.log"
ran=$(cd "$work/only" && echo *)
[ "$ran" = "v0 v3 v6" ] || fail "--only ran $ran"
[ "$(grep -o '^v[0-9]*' "$work/only.log" | tr '\n' ' ')" = "v0 v3 v6 " ] || fail "--only order: $(cat "$work/only.log")"

# --shard I/N: the shards together run every variant exactly once.
for i in 0 1 2; do
  "$bin" batch "$variants" "$work/shards" --shard "$i/3" | grep -o '^v[0-9]*'
done >"$work/shards.ids"
[ "$(sort "$work/shards.ids" | tr '\n' ' ')" = "v0 v1 v2 v3 v4 v5 v6 " ] || fail "shards ran: $(tr '\n' ' ' <"$work/shards.ids")"
# --only and --shard together: the share of the chosen ones.
[ "$("$bin" batch "$variants" "$work/os" --only v1,v3,v6 --shard 1/2 | grep -o '^v[0-9]*')" = v3 ] ||
  fail "--only v1,v3,v6 --shard 1/2 should run v3 alone"
# --shard auto reads a Slurm job array's task of the environment.
ids=$(SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 \
  "$bin" batch "$variants" "$work/auto" --shard auto | grep -o '^v[0-9]*' | tr '\n' ' ')
[ "$ids" = "v1 v4 " ] || fail "--shard auto as task 1 of 3 ran: $ids"

# The same variants give the same plans.
for v in v0 v1 v3 v4 v6; do
  cmp "$work/all/$v/plan.json" "$work/shards/$v/plan.json" || fail "$v planned differently on a rerun"
done
echo "batch: statuses, --only, --shard and reruns as expected"
