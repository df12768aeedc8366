#!/usr/bin/env python3
"""Validates every scenes/*.json against scenes/scene.schema.json, and checks
that the schema rejects a few broken scenes the loader rejects too."""
import glob
import json
import os
import sys

import jsonschema

scenes = sys.argv[1]
with open(os.path.join(scenes, "scene.schema.json")) as f:
    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failed = 0
files = sorted(glob.glob(os.path.join(scenes, "*.json")))
for path in files:
    if path.endswith("scene.schema.json"):
        continue
    with open(path) as f:
        errors = list(validator.iter_errors(json.load(f)))
    for e in errors:
        print(f"{path}: {'/' + '/'.join(map(str, e.path))}: {e.message}")
    failed += bool(errors)
broken = [
    {"poles": [{"x": 0, "y": 0}], "start": [0, 1, 2, 3], "goal": [0, 1, 2, 3]},
    {"poles": [{"x": 0, "y": 0, "height": -1}], "start": [0, 1, 2, 3], "goal": [0, 1, 2, 3]},
    {"poles": [{"generator": "spiral"}], "start": [0, 1, 2, 3], "goal": [0, 1, 2, 3]},
    {"poles": [{"generator": "grid"}], "start": [0, 1, 2], "goal": [0, 1, 2, 3]},
    {"poles": [{"generator": "grid"}], "start": [0, 1, 2, 3], "goal": [0, 1, 2, 3], "dancr": {}},
    {"poles": [{"generator": "grid"}], "start": [0, 1, 2, 3]},
    {"poles": [{"generator": "grid"}], "start": [0, 1, 2, 3], "routine": {"steps": [{"gesture": "dance"}]}},
    {"poles": [{"generator": "grid"}], "start": [0, 1, 2, 3], "routine": {"tempo_bpm": 300, "steps": [{"hold": {}}]}},
]
for scene in broken:
    if validator.is_valid(scene):
        print(f"schema accepts a broken scene: {json.dumps(scene)}")
        failed += 1
print(f"{len(files) - 1} scenes checked, {failed} problems")
sys.exit(1 if failed else 0)
