#!/usr/bin/env bash
# Writes the .glb of a scene with `liondance animate --glb` and validates it
# with the Khronos glTF validator (installed by scripts/setup-node.sh, pinned
# by tests/animator/node/package-lock.json).
# Usage: validate_glb.sh LIONDANCE SCENE WORKDIR [ANIMATE OPTION]...
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1 scene=$2 work=$3
shift 3
bash "$here/../../scripts/setup-node.sh"
mkdir -p "$work"
"$bin" animate "$scene" "$@" -o "$work/validate.motion.json" --glb "$work/validate.glb"
ls -l "$work/validate.glb"
node "$here/node/validate_glb.js" "$work/validate.glb"
