#!/usr/bin/env bash
# Per-frame cost of liondance against Blender 3.4 (Debian's package) rendering
# the same clip with its Workbench engine, headless, at the same size:
#
#   1. liondance animate SCENE --glb lion.glb   (the clip's meshes, materials and animation)
#   2. liondance render SCENE --frames 0-(N-1) --size WxH   (timed end to end: start,
#      planning, animation, context, drawing, PNG files)
#   3. blender -b --factory-startup --python (this script's Python part): the
#      scene's fps set before the glTF is imported, a camera framing the lion,
#      Workbench at WxH, 5 AA samples (the closest to liondance's 4x MSAA; fewer
#      than Blender's default 8, which favours Blender), each of the N frames
#      rendered and written as PNG, timed one by one (import excluded).
#
# Prints both sets of per-frame times and the ratio Blender / liondance per
# frame: Blender's median frame (its first frame, which compiles shaders,
# excluded; favours Blender) over liondance's end-to-end wall / N (favours
# Blender too). Issue 9 asks for >= 12x. The same ratio in CPU time (user +
# system over all threads) follows: on a loaded machine wall times measure
# the load as much as the work.
#
#   scripts/dev/bench_blender.sh [--against OTHER] [LIONDANCE] [FRAMES] [WxH]
#       (default build/release/cli/liondance 30 1280x720)
#   BENCH_SCENE=scenes/default.json  BENCH_OUT=build/bench_blender
#
# --against OTHER: then the same with another liondance binary (its own
# export, so Blender renders that build's lion), right after, in OUT/against.
# Run it with a build of 8f2a421 (the plain look the issue measured at 18.6x)
# to see what this machine gives the baseline: the host's speed varies, so
# only runs side by side compare.
#
# Blender is not part of setup.sh or CI: if it is missing, this script says
# how to install it (apt-get install -y --no-install-recommends blender
# python3-numpy; about 300 MB) and exits 2. Both run on the CPU here
# (llvmpipe through OSMesa/EGL for liondance, surfaceless EGL for Blender).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
against=
positional=()
while (($#)); do
  case "$1" in
    --against)
      (($# >= 2)) || { echo "bench_blender.sh: --against needs a liondance binary" >&2; exit 2; }
      against=$(realpath "$2")
      [ -x "$against" ] || { echo "bench_blender.sh: --against: no liondance at $2" >&2; exit 2; }
      shift 2 ;;
    *) positional+=("$1"); shift ;;
  esac
done
set -- "${positional[@]+"${positional[@]}"}"
bin=$(realpath "${1:-$root/build/release/cli/liondance}")
frames=${2:-30}
size=${3:-1280x720}
scene=$(realpath "${BENCH_SCENE:-$root/scenes/default.json}")
out=${BENCH_OUT:-$root/build/bench_blender}
width=${size%x*} height=${size#*x}
if ! command -v blender >/dev/null; then
  echo "bench_blender.sh: blender is not installed; as root: apt-get install -y --no-install-recommends blender python3-numpy" >&2
  exit 2
fi
[ -x "$bin" ] || { echo "bench_blender.sh: no liondance at $bin (build it, or pass its path)" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")

"$bin" animate "$scene" -o "$out/motion.json" --glb "$out/lion.glb" >/dev/null
fps=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["fps"])' "$out/motion.json")

# liondance, end to end (plans and animates again, as a user's render does).
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date +%s.%N)
/usr/bin/time -f '%U %S' -o "$out/liondance.cpu" \
  "$bin" render "$scene" --frames "0-$((frames - 1))" --size "$size" --quiet -o "$out/liondance/" >"$out/liondance.log"
end=$(date +%s.%N)
ld_cpu=$(awk '{print $1 + $2}' "$out/liondance.cpu")
ld_total=$(python3 -c "print(f'{$end - $start:.3f}')")

cat >"$out/blender_bench.py" <<'PY'
import sys, time, json, statistics
import numpy
numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool (gone in numpy 1.24)
import bpy
from mathutils import Vector

glb, outdir, frames, width, height, fps = sys.argv[sys.argv.index('--') + 1:]
frames, width, height = int(frames), int(width), int(height)
scene = bpy.context.scene
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)
scene.render.fps = round(float(fps))  # before the import, so keyframes land on frames
scene.render.fps_base = 1.0
t0 = time.perf_counter()
bpy.ops.import_scene.gltf(filepath=glb)
import_s = time.perf_counter() - t0
scene.frame_set(0)
meshes = [o for o in scene.objects if o.type == 'MESH']
lo, hi = Vector((1e9, 1e9, 1e9)), Vector((-1e9, -1e9, -1e9))
for o in meshes:
    for corner in o.bound_box:
        p = o.matrix_world @ Vector(corner)
        lo = Vector(map(min, lo, p)); hi = Vector(map(max, hi, p))
centre, size = (lo + hi) / 2, max((hi - lo).length, 1.0)
target = bpy.data.objects.new('target', None)
scene.collection.objects.link(target)
target.location = centre
cam = bpy.data.objects.new('camera', bpy.data.cameras.new('camera'))
scene.collection.objects.link(cam)
cam.location = centre + Vector((0.0, -0.9 * size, 0.45 * size))
track = cam.constraints.new('TRACK_TO')
track.target = target
scene.camera = cam
scene.render.engine = 'BLENDER_WORKBENCH'
scene.display.render_aa = '5'
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = 'PNG'
times, cpu = [], []
for f in range(frames):
    scene.frame_set(f)
    scene.render.filepath = f'{outdir}/frame_{f:04d}.png'
    t, c = time.perf_counter(), time.process_time()  # wall; CPU of all the process's threads
    bpy.ops.render.render(write_still=True)
    times.append(time.perf_counter() - t)
    cpu.append(time.process_time() - c)
with open(f'{outdir}/times.json', 'w') as fh:
    json.dump({'import_s': import_s, 'frames': times, 'cpu': cpu, 'meshes': len(meshes)}, fh)
PY
mkdir -p "$out/blender"
blender -b --factory-startup --python "$out/blender_bench.py" -- "$out/lion.glb" "$out/blender" "$frames" \
  "$width" "$height" "$fps" >"$out/blender.log" 2>&1 || { tail -30 "$out/blender.log"; exit 3; }

load_end=$(cut -d' ' -f1-3 /proc/loadavg)
python3 - "$out/blender/times.json" "$ld_total" "$frames" "$size" "$(nproc)" "$load_start" "$load_end" \
  "$(grep -o 'in [0-9.]* s ([0-9.]* fps)' "$out/liondance.log" || true)" "$ld_cpu" <<'PY'
import json, statistics, sys
b = json.load(open(sys.argv[1]))
ld_total, n, size = float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
ld = ld_total / n
times = b['frames']
warm = times[1:] if len(times) > 1 else times
print(f"clip: {n} frames at {size}, {b['meshes']} meshes in the .glb; {sys.argv[5]} CPUs, "
      f"load average {sys.argv[6]} at the start, {sys.argv[7]} at the end")
print(f"liondance: {ld_total:.2f} s end to end, {ld * 1000:.1f} ms per frame (drawing and files alone: {sys.argv[8]})")
print("blender workbench per frame (s): " + " ".join(f"{t:.2f}" for t in times))
print(f"blender: import {b['import_s']:.2f} s; first frame {times[0]:.2f} s; median of the rest "
      f"{statistics.median(warm):.3f} s, mean {statistics.mean(warm):.3f} s")
print(f"ratio (blender median frame / liondance frame): {statistics.median(warm) / ld:.1f}x (issue 9 asks >= 12x)")
# CPU time (user + system, every thread) is the fairer measure on a loaded machine.
ld_cpu = float(sys.argv[9]) / n
warm_cpu = b['cpu'][1:] if len(b['cpu']) > 1 else b['cpu']
print(f"cpu per frame: liondance {ld_cpu * 1000:.1f} ms (end to end / {n}); blender median {statistics.median(warm_cpu) * 1000:.1f} ms; "
      f"ratio {statistics.median(warm_cpu) / ld_cpu:.1f}x")
PY

if [[ -n $against ]]; then
  echo
  echo "== the same with $against, right after"
  BENCH_SCENE="$scene" BENCH_OUT="$out/against" bash "$0" "$against" "$frames" "$size"
fi
