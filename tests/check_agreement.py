#!/usr/bin/python3
"""check_agreement.py A.json B.json KEY=TOL ...: each KEY of the two
summaries agrees to the relative tolerance TOL, |a - b| <= TOL |b| (B is the
reference). Prints every comparison; exits 1 if one fails."""
import json
import sys
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import summary_file  # noqa: E402

a, b = (summary_file.load(f) for f in sys.argv[1:3])
bad = 0
for pair in sys.argv[3:]:
    key, tolerance = pair.split("=")
    x, y = a[key], b[key]
    difference = (x - y) / y
    ok = abs(difference) <= float(tolerance)
    bad += not ok
    print(f"{key}: {x:.8g} against {y:.8g}: {difference:+.3g} (allowed +-{float(tolerance):.3g})"
          + ("" if ok else "  FAILED"))
sys.exit(1 if bad else 0)
