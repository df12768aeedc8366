#!/usr/bin/env python3
"""The layout's rule, checked: base/ includes no stage; a stage includes only
base/, its own headers, and the contracts of the stages before it (the
planner's scene, configuration, its derived geometry of SPEC §2, and the plan;
the animator's motion, the lion's skinned meshes built from it, and the parts
that the renderer and the export both draw); only cli/ sees everything. Prints
each violation."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else '.')
contracts = {
    'planner': {'scene.h', 'configuration.h', 'geometry.h', 'plan.h'},
    'animator': {'motion.h', 'lion_skin.h', 'lion_parts.h'},
}
order = ['base', 'farm', 'planner', 'animator', 'offscreen']
include = re.compile(r'^\s*#\s*include\s+"liondance/([a-z_]+)/([^"]+)"', re.M)
bad = []
checked = 0
for stage in order:
    for path in sorted((root / stage).rglob('*')):
        if path.suffix not in ('.h', '.cpp', '.in'):
            continue
        checked += 1
        for other, header in include.findall(path.read_text()):
            if other in (stage, 'base'):
                continue
            if other not in order or order.index(other) > order.index(stage):
                bad.append(f'{path.relative_to(root)}: includes liondance/{other}/{header}: a later stage')
            elif other != 'farm' and header not in contracts.get(other, set()):  # farm: all of include/
                bad.append(f'{path.relative_to(root)}: includes liondance/{other}/{header}, '
                           f'which is not part of the {other} contract {sorted(contracts.get(other, []))}')
for line in bad:
    print(line)
print(f'check_layout: {checked} files, {len(bad)} violation(s)')
sys.exit(1 if bad or checked == 0 else 0)
