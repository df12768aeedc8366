#!/usr/bin/env python3
"""Checks a plan's top view: well-formed SVG, one circle per pole, the goal's
head poles white (potential 0), every configuration number labelled. A
routine's plan (it has "steps") is shaded toward where the lion is headed:
its failed travel's goal, else its last configuration."""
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
head = plan["goal"][:2]
if "steps" in plan:
    goal = (plan.get("failure") or {}).get("goal")
    if goal:
        head = goal["head_on"] if "head_on" in goal else goal["to"][:2]
    elif plan["configurations"]:
        head = plan["configurations"][-1][:2]
for goal_pole in head:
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
