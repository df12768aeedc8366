#!/usr/bin/env bash
# Installs the Node packages the tests use, each folder tests/*/node pinned
# by its package-lock.json, from the npm registry. Idempotent.
# - tests/animator/node: the Khronos glTF validator (gltf-validator).
# - tests/reports/node: playwright-core 1.61.1 (the last release that runs
#   on Node 18, Debian 12's nodejs; later ones want Node 20), which drives Debian's
#   chromium (scripts/setup.sh) for the HTML report checks. It downloads no
#   browser (only the `playwright` package does, on install); the skip
#   variables below say so to any that would.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 PUPPETEER_SKIP_DOWNLOAD=1
for dir in "$root"/tests/*/node; do
  [ -f "$dir/package.json" ] || continue
  if [ ! -d "$dir/node_modules" ] || [ "$dir/package-lock.json" -nt "$dir/node_modules" ]; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error && touch node_modules)
  fi
done
