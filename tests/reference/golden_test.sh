#!/usr/bin/env bash
# Golden-frame regression test: the whole pipeline (plan, animate, render)
# against the reviewed frames of the reference set "golden"
# (tests/reference/golden/, listed in tests/reference/manifest.json), through
# `liondance compare`. The actual frames, one heat map per frame, the JSON
# report and the HTML page (OUT/report/index.html: reference, new and heat
# map side by side, worst first) are written to OUT (the build tree); a
# failure prints where they are.
# To accept reviewed frames as the new references: tests/reference/accept.sh golden.
#   golden_test.sh LIONDANCE OUT [FRAMES]
# FRAMES: a folder already holding a render of the default scene at the
# golden settings (.ci/demo.sh passes the demo's); its golden frames
# are compared instead of rendering them again.
set -uo pipefail
bin=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
manifest=$here/manifest.json
# The manifest's thresholds (in 1/255, and a percent of the pixels) and the set's images.
read -r large large_percent mean images < <(/usr/bin/python3 - "$manifest" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
t = m["thresholds"]
print(t["large_difference"] / 255, t["max_large_percent"], t["max_mean_difference"] / 255,
      ",".join(m["sets"]["golden"]["images"]))
PY
) || { echo "cannot read $manifest"; exit 1; }
if [ $# -ge 3 ]; then
  rm -rf "$out/actual"
  mkdir -p "$out/actual"
  for f in ${images//,/ }; do
    cp "$3/$f" "$out/actual/" 2>/dev/null || echo "missing from $3: $f"
  done
else
  bash "$here/render_golden.sh" "$bin" "$out/actual" || { echo "rendering the golden frames failed"; exit 1; }
fi

# Thresholds (the manifest's, shared with every reference check), per channel
# of the 8-bit sRGB frames (values 0..1):
# - llvmpipe is deterministic: on one machine (and one Mesa build) the frames
#   are byte-identical to the references, so any difference at all warns
#   (--warn and --warnpercent at their defaults, 1e-6 and 0; a WARN still
#   passes, and says so).
# - Another Mesa/LLVM release rasterises edge pixels a little differently
#   (pole silhouettes, MSAA coverage): up to max_large_percent (0.5 %) of the
#   pixels (288 of 57 600) may have a channel differing by more than
#   large_difference (8/255) before the frame fails (--fail, --failpercent).
#   There is no --hardfail: a moved edge pixel can swap sky for pole, a
#   full-range difference.
# - And the mean absolute difference must stay under max_mean_difference
#   (0.5/255; checked from the report below). A camera, lighting, geometry or
#   motion change moves far more than either.
mean_limit=$mean
"$bin" compare "$here/golden" "$out/actual" --fail "$large" --failpercent "$large_percent" \
  --diff "$out/diff" --json "$out/report.json" --report "$out/report"
code=$?
if [ "$code" -le 1 ] && ! /usr/bin/python3 - "$out/report.json" "$mean_limit" <<'PY'; then
import json, sys
report, limit = json.load(open(sys.argv[1])), float(sys.argv[2])
over = [(p['name'], p['metrics']['mean_error']) for p in report['pairs'] if p['metrics']['mean_error'] > limit]
for name, mean in over:
    print(f'{name}: mean error {mean:.6g} is over {limit:.6g} ({limit * 255:g}/255)')
sys.exit(1 if over else 0)
PY
  code=2
fi
if [ "$code" -gt 1 ]; then
  echo "golden frames differ from tests/reference/golden (exit $code):"
  echo "  actual frames: $out/actual"
  echo "  heat maps:     $out/diff"
  echo "  report:        $out/report.json"
  echo "  page:          $out/report/index.html (open it in a browser)"
  echo "if the change is intended, look at them, then run tests/reference/accept.sh golden"
  exit 1
fi
echo "golden frames match (compare exit $code)"
