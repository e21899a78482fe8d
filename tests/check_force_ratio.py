#!/usr/bin/python3
"""check_force_ratio.py A.json B.json LOW HIGH: the total force of run A
over that of run B, minus one, must lie in [LOW, HIGH]."""
import json
import sys

a, b = (json.load(open(f))["total_force"] for f in sys.argv[1:3])
low, high = float(sys.argv[3]), float(sys.argv[4])
excess = a / b - 1
print(f"force {a:.6g} against {b:.6g}: {excess:+.2%} (allowed {low:+.0%} ... {high:+.0%})")
sys.exit(0 if low <= excess <= high else 1)
