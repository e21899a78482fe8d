#!/usr/bin/python3
"""Check an output directory: the summary's required keys, the history's
columns and its first row (the paper's p^0 = 1 on every cell), the profiles."""
import csv
import os
import sys
import dualcontact

d = sys.argv[1]
s = dualcontact.load_summary(os.path.join(d, "summary.json"))
required = ["engine", "algorithm", "converged", "stop_reason", "iterations",
            "total_force", "max_pressure", "contact_area", "hertz_total_force",
            "hertz_max_pressure", "hertz_contact_radius"]
missing = [k for k in required if k not in s]
assert not missing, f"summary.json lacks {missing}"
assert s["total_force"] > 0 and s["max_pressure"] > 0, "forces are positive magnitudes"

rows = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
assert rows[0]["iteration"] == "0"
cells = s["grid_cells_per_side"] ** 2
assert abs(float(rows[0]["pressure_norm"]) - cells) < 1e-9, "||p^0|| = sum of 1 over the cells"
assert len(rows) == s["iterations"] + 1, "one history row per iteration"
assert float(rows[-1]["max_change"]) < 1e-6

final = list(csv.DictReader(open(os.path.join(d, "profile_final.csv"))))
assert len(final) == s["grid_cells_per_side"]
peak = max(float(r["pressure"]) for r in final)
assert abs(peak - s["max_pressure"]) <= 0.05 * s["max_pressure"], "profile peak ~ max pressure"
print("outputs of", d, "are complete")
