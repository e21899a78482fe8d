#!/usr/bin/python3
"""A height-map run (OUT, of SCENE) against the same scene with
Stamp/Shape = paraboloid, run here: the same force, contact area, maximum
pressure and iterations (the map holds the paraboloid at the grid's cell
centres, so it is taken as it is); parameters.prm names the map by its
absolute path, so that it reruns from the output folder.

  check_height_map.py OUT SCENE
"""
import os
import sys

import dualcontact
from dualcontact.results import load_summary

out, scene = sys.argv[1], sys.argv[2]
bad = []
mapped = load_summary(os.path.join(out, "summary.json"))
reference = dualcontact.run(scene, {"Stamp/Shape": "paraboloid"}).summary
for key in ("total_force", "contact_area", "max_pressure"):
    a, b = mapped[key], reference[key]
    if abs(a - b) > 1e-12 * abs(b):
        bad.append(f"{key}: height map {a!r}, paraboloid {b!r}")
if mapped["iterations"] != reference["iterations"]:
    bad.append(f"iterations: height map {mapped['iterations']}, paraboloid {reference['iterations']}")
if mapped["stamp"] != "height map":
    bad.append(f"the run's stamp is {mapped['stamp']!r}")
folder = os.path.dirname(os.path.abspath(scene))
expected = os.path.join(folder, "data", "paraboloid_33.txt")
with open(os.path.join(out, "parameters.prm")) as f:
    if not any(line.split("=", 1)[-1].strip() == expected for line in f if "set File" in line):
        bad.append(f"parameters.prm does not name the map as {expected}")
print("\n".join(bad) if bad else f"height map = paraboloid: force {mapped['total_force']!r}")
sys.exit(1 if bad else 0)
