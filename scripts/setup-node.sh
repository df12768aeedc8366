#!/usr/bin/env bash
# Installs the Node packages the tests use (the Khronos glTF validator),
# pinned by package-lock.json, from the npm registry. Idempotent.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
for dir in "$root"/tests/*/node; do
  [ -f "$dir/package.json" ] || continue
  if [ ! -d "$dir/node_modules" ] || [ "$dir/package-lock.json" -nt "$dir/node_modules" ]; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error && touch node_modules)
  fi
done
