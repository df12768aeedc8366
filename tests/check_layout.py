#!/usr/bin/env python3
"""The layout's rule, checked. Each stage's contract is the folder
`<stage>/include/liondance/<stage>/`; its private headers live in `<stage>/src/`.

- A stage includes base, its own headers, and only headers under the include/
  folder of an earlier stage (order: base, farm, planner, animator, offscreen,
  audio; a folder that does not exist is skipped). base includes no stage.
- A public header includes no private one (a quoted include that is not
  `liondance/...`), so the installed include/ stands alone.
- Nothing outside a stage reaches into its src/: no other folder includes a
  header of `<stage>/src/`, and no CMakeLists.txt outside the stage names its
  `liondance_<stage>_internal` target or its src/ folder, except tests/ and
  tools/ (tests, benchmarks, fuzzers and developer tools).
- include/ is exactly the contract: each public header is included by another
  folder (tests/ and tools/ do not count), or by a public header of its own
  stage that is.
Prints each violation; exits 1 on any, or when no file was checked."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else '.').resolve()
order = [s for s in ['base', 'farm', 'planner', 'animator', 'offscreen', 'audio'] if (root / s).is_dir()]
# Folders that may reach into a stage's src/ (through the internal targets)
# and whose includes do not make a header part of the contract.
tool_folders = {'tests', 'tools'}
sources = ('.h', '.hpp', '.c', '.cpp', '.in')


include_re = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
stage_include_re = re.compile(r'^liondance/([a-z_0-9]+)/(.+)$')


def header_name(path):
    return path.name[:-3] if path.name.endswith('.h.in') else path.name


def public_dir(stage):
    return root / stage / 'include' / 'liondance' / stage


public = {s: {header_name(p) for p in public_dir(s).glob('*') if p.is_file()} for s in order}
private = {s: {p.relative_to(root / s / 'src').as_posix()
               for p in (root / s / 'src').rglob('*') if p.suffix in ('.h', '.hpp')} for s in order}


def folders():
    for d in sorted(root.iterdir()):
        if d.is_dir() and not d.name.startswith('.') and not d.name.startswith('build') and d.name != 'shared':
            yield d.name


bad = []
checked = 0
# (stage, header) -> files outside the stage (tests and tools aside) that include it
users = {(s, h): set() for s in order for h in public[s]}
# (stage, header) -> the public headers of the same stage that include it
inner = {(s, h): set() for s in order for h in public[s]}

for folder in folders():
    stage = folder if folder in order else None
    tool = folder in tool_folders
    for path in sorted((root / folder).rglob('*')):
        if path.suffix not in sources or not path.is_file() or any(p.startswith('build') for p in path.parts):
            continue
        checked += 1
        rel = path.relative_to(root).as_posix()
        in_public = stage is not None and public_dir(stage) in path.parents
        for target in include_re.findall(path.read_text(errors='replace')):
            m = stage_include_re.match(target)
            if m:
                other, header = m.groups()
                if other not in order:
                    continue
                if tool:
                    continue
                if stage is not None and other != 'base' and other != stage and \
                        order.index(other) > order.index(stage):
                    bad.append(f'{rel}: includes liondance/{other}/{header}: a later stage')
                    continue
                if header not in public[other]:
                    bad.append(f'{rel}: includes liondance/{other}/{header}, which is not in '
                               f'{other}/include/liondance/{other}/ (the {other} contract)')
                    continue
                if other != stage:
                    users[(other, header)].add(rel)
                elif in_public:
                    inner[(other, header)].add(header_name(path))
                continue
            # A quoted include that is not liondance/...: the file's own folder's.
            if in_public:
                bad.append(f'{rel}: a public header includes "{target}", which is not in include/')
                continue
            if tool or (path.parent / target).is_file():
                continue
            for other in order:
                if other != stage and target in private[other]:
                    bad.append(f'{rel}: includes "{target}" of {other}/src/: private to {other} '
                               f'(only tests/ and tools/ reach it, through liondance_{other}_internal)')

# CMake: only tests/ and tools/ (and the stage itself) name a stage's internal target or src/.
for cmake in sorted(root.rglob('CMakeLists.txt')):
    rel_parts = cmake.relative_to(root).parts
    if rel_parts[0].startswith('build') or rel_parts[0].startswith('.') or rel_parts[0] in tool_folders:
        continue
    checked += 1
    text = cmake.read_text()
    for other in order:
        if rel_parts[0] == other:
            continue
        if re.search(rf'\bliondance_{other}_internal\b', text):
            bad.append(f'{"/".join(rel_parts)}: links liondance_{other}_internal: only tests/ and tools/ may')
        if re.search(rf'(^|[/{{}}\s]){other}/src\b', text):
            bad.append(f'{"/".join(rel_parts)}: names {other}/src: private to {other}')

# include/ is exactly the contract: used from outside, or by a used public header.
for stage in order:
    used = {h for h in public[stage] if users[(stage, h)]}
    grew = True
    while grew:
        grew = False
        for h in public[stage]:
            if h not in used and inner[(stage, h)] & used:
                used.add(h)
                grew = True
    for h in sorted(public[stage] - used):
        rel = next(p for p in public_dir(stage).glob('*') if header_name(p) == h).relative_to(root).as_posix()
        bad.append(f'{rel}: included by no other folder: private, it belongs in {stage}/src/')

for line in bad:
    print(line)
print(f'check_layout: stages {", ".join(order)}; {checked} files, {len(bad)} violation(s)')
sys.exit(1 if bad or checked == 0 else 0)
