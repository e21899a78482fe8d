#!/usr/bin/python3
"""The friction outputs of a Cattaneo-Mindlin run: the summary has the
friction keys and they are consistent (stick + slip = contact area, the
stick radius within a cell of Cattaneo-Mindlin's), the VTU carries the
tangential traction and the status, the profile the tangential columns;
and a run in several tangential steps agrees with the one-step run (the
loading is monotone, so the path must not matter) to 1 %."""
import csv
import os
import sys
import dualcontact

out, one_step = sys.argv[1], sys.argv[2]
s = dualcontact.load_summary(os.path.join(out, "summary.json"))
bad = []
for key in ["tangential_force_x", "stick_area", "slip_area", "stick_radius",
            "cattaneo_mindlin_stick_radius", "friction_coefficient", "tangential_force_ratio"]:
    if key not in s:
        bad.append(f"summary.json lacks {key}")
if not bad:
    h = s["grid_side"] / s["grid_cells_per_side"]
    if abs(s["stick_area"] + s["slip_area"] - s["contact_area"]) > 1e-12:
        bad.append("stick + slip areas differ from the contact area")
    if abs(s["stick_radius"] - s["cattaneo_mindlin_stick_radius"]) > h:
        bad.append("stick radius more than a cell from Cattaneo-Mindlin's")
    if s["load_steps"] != 4:
        bad.append(f"load_steps {s['load_steps']}, expected 1 normal + 3 tangential")
    reference = dualcontact.load_summary(one_step)
    for key in ["tangential_force_x", "total_force", "stick_area"]:
        if abs(s[key] / reference[key] - 1) > 0.01:
            bad.append(f"{key}: {s[key]} in steps against {reference[key]} in one")
vtu = open(os.path.join(out, "surface.vti")).read()
for field in ["traction_t1", "traction_t2", "status"]:
    if f'Name="{field}"' not in vtu:
        bad.append(f"surface.vti lacks {field}")
header = next(csv.reader(open(os.path.join(out, "profile_final.csv"))))
if "traction_t1" not in header:
    bad.append("profile_final.csv lacks traction_t1")
print("\n".join(bad) if bad else "friction outputs complete and consistent")
sys.exit(1 if bad else 0)
