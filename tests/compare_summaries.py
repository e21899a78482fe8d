#!/usr/bin/python3
"""Compare two summary.json files: equal to a relative tolerance (results
must not depend on the number of MPI ranks, nor on primal against dual)."""
import argparse
import json
import sys
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import summary_file  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("first")
parser.add_argument("second")
parser.add_argument("--tolerance", type=float, default=1e-9)
parser.add_argument("--physics-only", action="store_true",
                    help="compare the contact answer only, not the iteration count "
                         "(primal against dual)")
parser.add_argument("--keys", default="",
                    help="comma-separated further keys to compare (friction, rolling)")
args = parser.parse_args()
KEYS = ["converged", "total_force", "max_pressure", "centre_pressure", "contact_area", "depth"]
if not args.physics_only:
    KEYS.insert(1, "iterations")
KEYS += [k for k in args.keys.split(",") if k]

a, b = (summary_file.load(f) for f in (args.first, args.second))
tolerance = args.tolerance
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
