#!/usr/bin/env bash
# `liondance compare` end to end, as a user runs it: the heat map's size and
# pixels, the JSON report's verdicts, and a program without its helper.
#   compare_flow.sh LIONDANCE IMAGES_DIR SCRATCH_DIR
# IMAGES_DIR is what make_compare_images.sh made.
set -uo pipefail
bin=$1
images=$2
scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
rm -rf "$scratch"
mkdir -p "$scratch"
fail() {
  echo "FAILED: $*"
  exit 1
}
run() {  # run EXPECTED_CODE COMMAND...: the output goes to $scratch/log
  local expected=$1
  shift
  "$@" >"$scratch/log" 2>&1
  local code=$?
  [ "$code" -eq "$expected" ] || { cat "$scratch/log"; fail "exit $code, expected $expected: $*"; }
}

# Two images: the diff is the images' size, white where the red pixel is, black elsewhere.
run 2 "$bin" compare "$images/a.png" "$images/spot.png" --diff "$scratch/spot_diff.png" --json "$scratch/spot.json"
"$python" "$here/check_png.py" "$scratch/spot_diff.png" 64x64 10,20=255,255,255 0,0=0,0,0 11,20=0,0,0 ||
  fail "heat map of one changed pixel"
"$python" - "$scratch/spot.json" <<'PY' || fail "JSON report of two images"
import json, sys
r = json.load(open(sys.argv[1]))
assert r['format'] == 'liondance-compare/1', r['format']
assert (r['verdict'], r['exit_code'], r['inputs']) == ('fail', 2, 'images'), r
(p,) = r['pairs']
m = p['metrics']
assert p['verdict'] == 'fail' and p['exit_code'] == 2, p
assert m['max_at'] == {'x': 10, 'y': 20, 'channel': 'G'}, m['max_at']
assert abs(m['max_error'] - 128 / 255) < 1e-6, m['max_error']
assert m['pixels_over_fail'] == 1 and m['pixels'] == 64 * 64, m
assert abs(m['psnr_db'] - 42.1328) < 1e-3, m['psnr_db']
assert r['thresholds']['hardfail'] is None and r['thresholds']['fail'] == 1e-6, r['thresholds']
PY

# Identical images: PSNR is infinite (null in JSON), the heat map all black.
run 0 "$bin" compare "$images/a.png" "$images/same.png" --diff "$scratch/same_diff.png" --json "$scratch/same.json"
"$python" "$here/check_png.py" "$scratch/same_diff.png" 64x64 10,20=0,0,0 || fail "heat map of identical images"
"$python" -c "import json,sys; r=json.load(open(sys.argv[1])); m=r['pairs'][0]['metrics']; assert r['verdict']=='pass' and m['psnr_db'] is None and m['max_at'] is None, r" \
  "$scratch/same.json" || fail "JSON report of identical images"

# Folders: one diff per compared frame, named as the frame; each pair's verdict in the report.
run 4 "$bin" compare "$images/A" "$images/B" --diff "$scratch/diffs" --json "$scratch/folders.json"
for f in frame_0000.png frame_0001.png; do
  "$python" "$here/check_png.py" "$scratch/diffs/$f" 64x64 || fail "folder heat map $f"
done
[ -s "$scratch/diffs/frame_0000.exr" ] || fail "no heat map for the EXR frame"
[ ! -e "$scratch/diffs/frame_0002.png" ] || fail "a heat map for a missing frame"
"$python" - "$scratch/folders.json" <<'PY' || fail "JSON report of folders"
import json, sys
r = json.load(open(sys.argv[1]))
verdicts = {p['name']: p['verdict'] for p in r['pairs']}
assert verdicts == {'frame_0000.exr': 'pass', 'frame_0000.png': 'pass', 'frame_0001.png': 'fail',
                    'frame_0002.png': 'missing'}, verdicts
assert (r['verdict'], r['exit_code'], r['inputs']) == ('missing', 4, 'folders'), r
assert r['counts'] == {'pass': 2, 'warn': 0, 'fail': 1, 'mismatch': 0, 'unreadable': 0, 'missing': 1}, r['counts']
missing = [p for p in r['pairs'] if p['verdict'] == 'missing'][0]
assert 'B/frame_0002.png: no such file' in missing['reason'], missing
PY
leftovers=$(find "$scratch" -name '*.tmp-*')
[ -z "$leftovers" ] || fail "temporary files left behind: $leftovers"

# The program without its helper beside it says so: exit 3.
mkdir -p "$scratch/lonely"
cp "$bin" "$scratch/lonely/liondance"
run 3 "$scratch/lonely/liondance" compare "$images/a.png" "$images/same.png"
grep -q "cannot run liondance-compare: not found beside $scratch/lonely/liondance" "$scratch/log" ||
  { cat "$scratch/log"; fail "message of a missing helper"; }
echo "compare flow passed"
