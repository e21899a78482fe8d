#!/usr/bin/python3
"""Compare the physics in two summary.json files: equal to a relative
tolerance (results must not depend on the number of MPI ranks)."""
import json
import sys

KEYS = ["converged", "iterations", "total_force", "max_pressure",
        "centre_pressure", "contact_area", "depth"]

a, b = (json.load(open(f)) for f in sys.argv[1:3])
tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-9
bad = []
for key in KEYS:
    x, y = a[key], b[key]
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        if abs(x - y) > tolerance * max(1.0, abs(x), abs(y)):
            bad.append(f"{key}: {x} vs {y}")
    elif x != y:
        bad.append(f"{key}: {x} vs {y}")
print("\n".join(bad) if bad else "summaries agree on " + ", ".join(KEYS))
sys.exit(1 if bad else 0)
