#!/usr/bin/env bash
# Installs every Debian 12 package liondance needs to build, test and render.
# Idempotent: packages already present are left as they are.
#   scripts/setup.sh [--check]   --check: list the missing packages and exit 1
#                                if any is missing, installing nothing
set -euo pipefail
check=0
case "${1:-}" in
"") ;;
--check) check=1 ;;
*)
  echo "usage: scripts/setup.sh [--check]" >&2
  exit 2
  ;;
esac

packages=(
  build-essential cmake pkg-config git ca-certificates
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libcli11-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libpng-dev libdeflate-dev time
  python3 python3-glad python3-jsonschema python3-matplotlib
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  nodejs ffmpeg parallel
  libsndfile1-dev aubio-tools
  imagemagick fonts-dejavu-core
  chromium
  munge slurmctld slurmd slurm-client
)
# Debian ships npm apart from nodejs; NodeSource's nodejs bundles it and
# conflicts with Debian's npm package, so ask for npm only where it is missing.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((check)); then
  ((${#missing[@]} == 0)) || { echo "setup: missing: ${missing[*]}" >&2; exit 1; }
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
