#!/usr/bin/env python3
"""Checks a plan's top view: well-formed SVG, one circle per pole, the goal's
head poles white (potential 0), every configuration number labelled."""
import json
import sys
import xml.etree.ElementTree as ET

svg_path, plan_path, poles = sys.argv[1], sys.argv[2], int(sys.argv[3])
ns = {"s": "http://www.w3.org/2000/svg"}
root = ET.parse(svg_path).getroot()
circles = root.findall("s:circle", ns)
plan = json.load(open(plan_path))
problems = []
if len(circles) != poles:
    problems.append(f"{len(circles)} circles for {poles} poles")
for foot in (0, 1):
    goal_pole = plan["goal"][foot]
    if circles[goal_pole].get("fill") != "#ffffff":
        problems.append(f"goal pole {goal_pole} is {circles[goal_pole].get('fill')}, not white")
labelled = set()
for text in root.findall("s:text", ns):
    for part in (text.text or "").split(","):
        labelled.add(int(part))
missing = set(range(len(plan["configurations"]))) - labelled
if missing:
    problems.append(f"configurations without labels: {sorted(missing)}")
for p in problems:
    print(p)
print(f"{len(circles)} poles, {len(labelled)} configurations labelled, {len(problems)} problems")
sys.exit(1 if problems else 0)
