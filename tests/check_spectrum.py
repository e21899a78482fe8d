#!/usr/bin/python3
"""The FEM primal's compliance and the dual's stiffness on the whole of S_c
are inverse to each other, so their extreme eigenvalues are reciprocal and
their condition numbers equal (Output/Spectrum steps, measured in the
area-weighted inner product in which both are symmetric).

  check_spectrum.py PRIMAL_SUMMARY DUAL_SUMMARY [TOLERANCE]
"""
import sys
import dualcontact

primal, dual = (dualcontact.load_summary(p) for p in sys.argv[1:3])
tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
bad = []
for name, s in (("primal", primal), ("dual", dual)):
    print(f"{name}: [{s['lambda_min']}, {s['lambda_max']}] in {s['spectrum_steps']} steps "
          f"on {s['contact_points']} points")
    if not s["lambda_min"] > 0:
        bad.append(f"{name}: lambda_min = {s['lambda_min']} is not positive")
    if s["spectrum_steps"] > s["contact_points"]:
        bad.append(f"{name}: {s['spectrum_steps']} Lanczos steps on {s['contact_points']} points")
for a, b in (("lambda_max", "lambda_min"), ("lambda_min", "lambda_max")):
    product = primal[a] * dual[b]
    print(f"primal {a} x dual {b} = {product}")
    if abs(product - 1) > tolerance:
        bad.append(f"primal {a} x dual {b} = {product}, not 1")
for message in bad:
    print("FAIL:", message)
sys.exit(1 if bad else 0)
