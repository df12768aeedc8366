#!/usr/bin/env bash
# The READMEs' settings tables are generated from the settings tables in the
# code (base/settings_table.h): each block
#   <!-- settings: SECTION... -->
#   ...
#   <!-- end settings -->
# in README.md, animator/README.md and offscreen/README.md holds exactly what
# `liondance scene --settings SECTION...` prints. This script rewrites the
# blocks; with --check it changes nothing and fails naming each block that
# differs (ctest runs it so: cli.readme_settings_tables).
#
# usage: scripts/dev/readme_tables.sh [--check] [LIONDANCE]
#   LIONDANCE: the program (default: build/release/cli/liondance)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
bin="${1:-$root/build/release/cli/liondance}"
if [ ! -x "$bin" ]; then
  echo "readme_tables: $bin is not an executable liondance (build it, or name it)" >&2
  exit 2
fi
python3 - "$root" "$bin" "$check" <<'PY'
import re, subprocess, sys
root, binary, check = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
block = re.compile(r"(<!-- settings: ([a-z ]+) -->\n)(.*?)(<!-- end settings -->)", re.S)
stale = []
for name in ("README.md", "animator/README.md", "offscreen/README.md"):
    path = f"{root}/{name}"
    text = open(path, encoding="utf-8").read()
    def table(m):
        sections = m.group(2).split()
        out = subprocess.run([binary, "scene", "--settings", *sections], check=True,
                             capture_output=True, text=True).stdout
        if out != m.group(3):
            stale.append(f"{name}: settings {' '.join(sections)}")
        return m.group(1) + out + m.group(4)
    new = block.sub(table, text)
    if not block.search(text):
        stale.append(f"{name}: no <!-- settings: ... --> block")
    if not check and new != text:
        open(path, "w", encoding="utf-8").write(new)
if stale:
    verb = "differs from" if check else "was rewritten from"
    for s in stale:
        print(f"readme_tables: {s} {verb} `liondance scene --settings`", file=sys.stderr)
    if check:
        print("readme_tables: run scripts/dev/readme_tables.sh to rewrite them", file=sys.stderr)
        sys.exit(1)
PY
