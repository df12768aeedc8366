#!/usr/bin/env bash
# Golden-frame regression test: the whole pipeline (plan, animate, render)
# against reviewed frames in tests/golden/reference/, through `liondance
# compare`. The actual frames, one heat map per frame and the JSON report are
# written to OUT (the build tree); a failure prints where they are. To accept
# reviewed frames as the new references: scripts/accept_golden.sh.
#   golden_test.sh LIONDANCE OUT [FRAMES]
# FRAMES: a folder already holding a render of the default scene at the
# golden settings (.ci/demo.sh passes the demo's); its golden frames
# are compared instead of rendering them again.
set -uo pipefail
bin=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
if [ $# -ge 3 ]; then
  rm -rf "$out/actual"
  mkdir -p "$out/actual"
  for f in "$here"/reference/frame_*.png; do
    cp "$3/$(basename "$f")" "$out/actual/" 2>/dev/null || echo "missing from $3: $(basename "$f")"
  done
else
  bash "$here/render_frames.sh" "$bin" "$out/actual" || { echo "rendering the golden frames failed"; exit 1; }
fi

# Thresholds, per channel of the 8-bit sRGB frames (values 0..1):
# - llvmpipe is deterministic: on one machine (and one Mesa build) the frames
#   are byte-identical to the references, so any difference at all warns
#   (--warn and --warnpercent at their defaults, 1e-6 and 0; a WARN still
#   passes, and says so).
# - Another Mesa/LLVM release rasterises edge pixels a little differently
#   (pole silhouettes, MSAA coverage): up to 0.5 % of the pixels (288 of
#   57 600) may differ by more than 8/255 before the frame fails
#   (--fail 8/255 --failpercent 0.5). There is no --hardfail: a moved edge
#   pixel can swap sky for pole, a full-range difference.
# - And the mean absolute difference must stay under 0.5/255 (checked from
#   the report below). A camera, lighting, geometry or motion change moves far
#   more than either.
mean_limit=$(awk 'BEGIN { printf "%.9f", 0.5 / 255 }')
"$bin" compare "$here/reference" "$out/actual" --fail "$(awk 'BEGIN { printf "%.9f", 8 / 255 }')" --failpercent 0.5 \
  --diff "$out/diff" --json "$out/report.json"
code=$?
if [ "$code" -le 1 ] && ! /usr/bin/python3 - "$out/report.json" "$mean_limit" <<'PY'; then
import json, sys
report, limit = json.load(open(sys.argv[1])), float(sys.argv[2])
over = [(p['name'], p['metrics']['mean_error']) for p in report['pairs'] if p['metrics']['mean_error'] > limit]
for name, mean in over:
    print(f'{name}: mean error {mean:.6g} is over {limit:.6g} (0.5/255)')
sys.exit(1 if over else 0)
PY
  code=2
fi
if [ "$code" -gt 1 ]; then
  echo "golden frames differ from tests/golden/reference (exit $code):"
  echo "  actual frames: $out/actual"
  echo "  heat maps:     $out/diff"
  echo "  report:        $out/report.json"
  echo "if the change is intended, look at them, then run scripts/accept_golden.sh"
  exit 1
fi
echo "golden frames match (compare exit $code)"
