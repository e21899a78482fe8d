#!/usr/bin/python3
"""Compare two summary.json files (B is the reference).

By default: the contact answer and the iteration count equal to --tolerance,
relative to max(1, |a|, |b|) (results must not depend on the number of MPI
ranks, nor on primal against dual). With --relative KEY=TOL ...: only those
keys, each to its own tolerance relative to B, |a - b| <= TOL |b| (two
discretisations of one problem); every comparison is printed.
"""
import argparse
import sys
import dualcontact

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("first")
parser.add_argument("second")
parser.add_argument("--tolerance", type=float, default=1e-9)
parser.add_argument("--physics-only", action="store_true",
                    help="compare the contact answer only, not the iteration count "
                         "(primal against dual)")
parser.add_argument("--keys", default="",
                    help="comma-separated further keys to compare (friction, rolling)")
parser.add_argument("--relative", nargs="+", metavar="KEY=TOL",
                    help="compare only these keys, each relative to the second summary")
args = parser.parse_args()
a, b = dualcontact.load_summary(args.first), dualcontact.load_summary(args.second)
bad = []

if args.relative:
    for pair in args.relative:
        key, tolerance = pair.split("=")
        x, y = a[key], b[key]
        difference = (x - y) / y
        ok = abs(difference) <= float(tolerance)
        print(f"{key}: {x:.8g} against {y:.8g}: {difference:+.3g} (allowed +-{float(tolerance):.3g})"
              + ("" if ok else "  FAILED"))
        if not ok:
            bad.append(key)
    sys.exit(1 if bad else 0)

KEYS = ["converged", "total_force", "max_pressure", "centre_pressure", "contact_area", "depth"]
if not args.physics_only:
    KEYS.insert(1, "iterations")
KEYS += [k for k in args.keys.split(",") if k]
for key in KEYS:
    x, y = a[key], b[key]
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        if abs(x - y) > args.tolerance * max(1.0, abs(x), abs(y)):
            bad.append(f"{key}: {x} vs {y}")
    elif x != y:
        bad.append(f"{key}: {x} vs {y}")
print("\n".join(bad) if bad else "summaries agree on " + ", ".join(KEYS))
sys.exit(1 if bad else 0)
