#!/usr/bin/env bash
# Results of one build against another on every shipped scene: plans and
# motions byte for byte, frames pixel for pixel (idiff, zero tolerance), the
# .glb by content (its JSON chunk and its binary chunk, whatever the writer's
# layout). A refactor must pass this unchanged.
#
#   scripts/dev/regress.sh [--step N] OLD_LIONDANCE NEW_LIONDANCE [WORKDIR]
#
# Frames: every Nth frame (--step, default 10: frames 0, 10, 20 ...) of each
# scene at 320x180, 4x MSAA, OSMesa, PNG and EXR. Exit 0 when everything
# matches; 1 with the differing files listed; 2 usage.
set -euo pipefail
usage() {
  echo "usage: scripts/dev/regress.sh [--step N] OLD_LIONDANCE NEW_LIONDANCE [WORKDIR]" >&2
  exit 2
}
step=10
if [ "${1:-}" = --step ]; then
  [ $# -ge 2 ] && [[ $2 =~ ^[1-9][0-9]*$ ]] || usage
  step=$2
  shift 2
fi
[ $# -ge 2 ] && [ $# -le 3 ] || usage
old=$(realpath "$1")
new=$(realpath "$2")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${3:-$(mktemp -d)}
mkdir -p "$work"

glb_content() {  # the JSON chunk re-serialised with sorted keys, then the BIN chunk's digest
  python3 - "$1" <<'EOF'
import json, struct, sys, hashlib
data = open(sys.argv[1], 'rb').read()
magic, version, length = struct.unpack_from('<III', data, 0)
assert magic == 0x46546C67 and version == 2, 'not a glb'
off, out = 12, []
while off < length:
    n, kind = struct.unpack_from('<II', data, off)
    chunk = data[off + 8:off + 8 + n]
    if kind == 0x4E4F534A:
        doc = json.loads(chunk.decode().rstrip(' '))
        doc.get('asset', {}).pop('generator', None)
        out.append(json.dumps(doc, sort_keys=True))
    else:
        out.append(hashlib.sha256(chunk.rstrip(b'\0')).hexdigest())
    off += 8 + n
print('\n'.join(out))
EOF
}

run_build() {  # BIN OUTDIR
  local bin=$1 out=$2 scene name
  mkdir -p "$out"
  for scene in "$root"/scenes/*.json; do
    name=$(basename "$scene" .json)
    [ "$name" = scene.schema ] && continue
    "$bin" scene "$scene" --resolved >"$out/$name.resolved.json" 2>/dev/null || true
    if "$bin" plan "$scene" -o "$out/$name.plan.json" >/dev/null 2>&1; then
      "$bin" animate "$scene" --plan "$out/$name.plan.json" -o "$out/$name.motion.json" \
        --glb "$out/$name.glb" >/dev/null
      glb_content "$out/$name.glb" >"$out/$name.glb.content"
      rm "$out/$name.glb"
      local last
      last=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['frames'])-1)" "$out/$name.motion.json")
      "$bin" render "$scene" --motion "$out/$name.motion.json" -o "$out/${name}_####.png" --format both \
        --size 320x180 --samples 4 --backend osmesa --frames "0-${last}x$step" >/dev/null 2>&1
    fi
  done
}

echo "== old: $old (frames every $step)"
run_build "$old" "$work/old"
echo "== new: $new"
run_build "$new" "$work/new"
# render.json (the sequence's fps and size, written beside frames since the
# pipeline issue) has no counterpart in older builds.
rm -f "$work/old/render.json" "$work/new/render.json"

status=0
for a in "$work"/old/*; do
  f=$(basename "$a")
  b="$work/new/$f"
  if [ ! -e "$b" ]; then
    echo "missing in new: $f"
    status=1
    continue
  fi
  case "$f" in
  *.png | *.exr)
    if ! idiff -q -fail 0 -failpercent 0 -warn 0 "$a" "$b" >/dev/null 2>&1; then
      echo "pixels differ: $f"
      status=1
    fi
    ;;
  *)
    if ! cmp -s "$a" "$b"; then
      echo "bytes differ: $f"
      status=1
    fi
    ;;
  esac
done
for b in "$work"/new/*; do
  [ -e "$work/old/$(basename "$b")" ] || {
    echo "new only: $(basename "$b")"
    status=1
  }
done
n=$(find "$work/old" -type f | wc -l)
[ $status -eq 0 ] && echo "regress: all $n files match (plans, motions, resolved scenes byte-identical; glb content equal; frames pixel-identical)"
exit $status
