#!/usr/bin/env bash
# Gathers the fuzzers' seed corpora into OUT/TARGET/ from what the project
# already has (shipped scenes, the tests' data, the default assets, plans and
# motions the program writes) plus the few committed seeds in
# tests/fuzz/seeds/, and writes a libFuzzer dictionary OUT/TARGET.dict of the
# JSON keys and names the seeds use.
#   scripts/dev/fuzz_corpus.sh OUT [TARGET...]
# Plans and motions are written with $LIONDANCE, else build/release/cli/liondance,
# when one is there (scripts/test.sh builds it first); without one the
# committed seeds stand in.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1
shift
targets=("$@")
((${#targets[@]})) || targets=(scene plan motion model frame_spec)
rm -rf "$out"
mkdir -p "$out"
bin=${LIONDANCE:-$root/build/release/cli/liondance}
[ -x "$bin" ] || bin=

seed() {  # seed TARGET FILE...
  local t=$1
  shift
  mkdir -p "$out/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$out/$t/$(basename "$(dirname "$f")")_$(basename "$f")"; done
  return 0
}

for t in "${targets[@]}"; do
  mkdir -p "$out/$t"
  seed "$t" "$root"/tests/fuzz/seeds/"$t"/*
  case $t in
    scene)
      seed scene "$root"/scenes/*.json "$root"/tests/cli/data/*.json "$root"/tests/animator/data/*.json
      rm -f "$out/scene/scenes_scene.schema.json"
      ;;
    plan)
      [ -n "$bin" ] && "$bin" plan "$root/scenes/default.json" -o "$out/plan/default_plan.json" >/dev/null
      seed plan "$root"/tests/animator/data/bad_plan.json
      ;;
    motion)
      # A short motion keeps the fuzzer's inputs small: the tiny test scene, a still.
      [ -n "$bin" ] && "$bin" animate "$root/tests/cli/data/tiny.json" -o "$out/motion/tiny_motion.json" >/dev/null
      ;;
    model)
      seed model "$root"/scenes/assets/*.glb
      ;;
  esac
  # The dictionary: every JSON key and string value of the seeds, and JSON's own tokens.
  extra=()
  [ "$t" = scene ] && extra=("$root/scenes/scene.schema.json")  # every field's name, even those no seed uses
  python3 - "$out/$t" "$out/$t.dict" "${extra[@]}" <<'PY'
import json, os, sys
words = set()
def walk(v):
    if isinstance(v, dict):
        for k, x in v.items():
            words.add(k); walk(x)
    elif isinstance(v, list):
        for x in v: walk(x)
    elif isinstance(v, str) and len(v) < 40:
        words.add(v)
for path in [os.path.join(sys.argv[1], n) for n in os.listdir(sys.argv[1])] + sys.argv[3:]:
    raw = open(path, 'rb').read()
    if raw[:4] == b'glTF' and len(raw) > 20:  # a .glb's JSON chunk
        raw = raw[20:20 + int.from_bytes(raw[12:16], 'little')]
    try:
        walk(json.loads(raw))
    except ValueError:
        pass
tokens = ['{', '}', '[', ']', ':', ',', 'true', 'false', 'null', '-0', '1e999', '0.5', '\\"', '\\\\']
with open(sys.argv[2], 'w') as out:
    for w in sorted(words):  # as JSON strings, quotes included
        if w.isascii() and w.isprintable() and '"' not in w and '\\' not in w:
            out.write('"\\"' + w + '\\""\n')
    for w in tokens:
        out.write('"' + w + '"\n')
PY
  [ -s "$out/$t.dict" ] || rm -f "$out/$t.dict"
done
for t in "${targets[@]}"; do echo "fuzz seeds $t: $(find "$out/$t" -type f | wc -l) files"; done
