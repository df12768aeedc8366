# Sourced by the scripts/sweep tests (sweep_test.sh, sweep_cells_test.sh):
# their arguments PROGRAM SCENES_DIR WORKDIR, exit 77 (skipped) without GNU
# parallel, ImageMagick's montage or python3, `fail`, and a fresh WORKDIR.
# Sets LIONDANCE (exported, what scripts/sweep runs), scenes, work and root.
export LIONDANCE=$1
scenes=$2
work=$3
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
for tool in parallel montage python3; do
  command -v "$tool" >/dev/null || {
    echo "skipped: $tool is missing (bash scripts/setup.sh installs it)"
    exit 77
  }
done
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$work"
mkdir -p "$work"
