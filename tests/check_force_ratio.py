#!/usr/bin/python3
"""check_force_ratio.py A.json B.json|hertz LOW HIGH: the total force of run A
over that of run B (or over the Hertz value in A's own summary), minus one,
must lie in [LOW, HIGH]."""
import sys
import dualcontact

first = dualcontact.load_summary(sys.argv[1])
a = first["total_force"]
b = first["hertz_total_force"] if sys.argv[2] == "hertz" else dualcontact.load_summary(sys.argv[2])["total_force"]
low, high = float(sys.argv[3]), float(sys.argv[4])
excess = a / b - 1
print(f"force {a:.6g} against {b:.6g}: {excess:+.2%} (allowed {low:+.1%} ... {high:+.1%})")
sys.exit(0 if low <= excess <= high else 1)
