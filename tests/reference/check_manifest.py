#!/usr/bin/env python3
"""check_manifest.py REFERENCE_DIR: holds tests/reference/manifest.json and the
folders to each other. Each set's folder holds exactly the images the manifest
lists (a reference no check reads, or a check whose reference is gone, fails
here by name), each a PNG; the thresholds are the three numbers every check
reads, positive. Exit 0 when they agree, 1 with what differs."""

import json
import os
import sys

here = sys.argv[1]
manifest = json.load(open(os.path.join(here, "manifest.json")))
problems = []
thresholds = manifest.get("thresholds", {})
for key in ("large_difference", "max_large_percent", "max_mean_difference"):
    value = thresholds.get(key)
    if not isinstance(value, (int, float)) or isinstance(value, bool) or value <= 0:
        problems.append(f"thresholds/{key}: {value!r} is not a positive number")
for name, spec in manifest.get("sets", {}).items():
    folder = os.path.join(here, name)
    listed = set(spec.get("images", []))
    present = set(os.listdir(folder)) if os.path.isdir(folder) else set()
    for image in sorted(listed - present):
        problems.append(f"{name}/{image}: listed in manifest.json but missing")
    for image in sorted(present - listed):
        problems.append(f"{name}/{image}: not listed in manifest.json")
    for image in sorted(listed & present):
        with open(os.path.join(folder, image), "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                problems.append(f"{name}/{image}: not a PNG")
    for key in ("checked_by", "failures"):
        if not spec.get(key):
            problems.append(f"sets/{name}/{key}: missing")
folders = {d for d in os.listdir(here) if os.path.isdir(os.path.join(here, d))}
for d in sorted(folders - set(manifest.get("sets", {}))):
    problems.append(f"{d}/: a folder of references that manifest.json has no set for")
for p in problems:
    print(p)
if not problems:
    n = sum(len(s["images"]) for s in manifest["sets"].values())
    print(f"reference manifest: {n} images in {len(manifest['sets'])} sets, all present and listed")
sys.exit(1 if problems else 0)
