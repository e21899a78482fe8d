#!/usr/bin/python3
"""Tresca's law on a run of prm/cattaneo_mindlin.prm (nu = 0.5, no
coupling), from its output directory OUT:

  check_tresca.py OUT G [--full-slip] [--same-as OTHER_OUT ...]

- the disc: every slip point carries |t_T| = g to 1e-6, every stick point
  at most g, and no point outside contact any tangential traction
  (surface.vti);
- the summary: friction_coefficient 0, friction_bound g, friction_limit =
  g times the contact area (no share of the normal force), Q at most it,
  and every number finite (nothing was divided by a friction coefficient);
- --full-slip: no point sticks and Q/(g A) is 1 to 1e-3 (the tangential
  traction is g along the shift almost everywhere);
- --same-as: the other runs (other schemes) found the same Q, P and stick
  area to 1e-6.
"""
import argparse
import math
import os
import sys

import dualcontact
from dualcontact import vtu as vtu_arrays

parser = argparse.ArgumentParser()
parser.add_argument("out")
parser.add_argument("g", type=float)
parser.add_argument("--full-slip", action="store_true")
parser.add_argument("--same-as", nargs="*", default=[])
args = parser.parse_args()

s = dualcontact.load_summary(args.out)
fields = vtu_arrays.arrays(os.path.join(args.out, "surface.vti"))
bad = []
status, pressure = fields["status"], fields["pressure"]
tangent = [math.hypot(a, b) for a, b in zip(fields["traction_t1"], fields["traction_t2"])]
# status: 0 separated, 1 stick, 2 slip (doc/conventions.md)
slip = [t for t, k in zip(tangent, status) if k == 2]
stick = [t for t, k in zip(tangent, status) if k == 1]
apart = [t for t, k in zip(tangent, status) if k == 0]
if any(abs(t - args.g) > 1e-6 * args.g for t in slip):
    bad.append(f"a slip point's |t_T| is {max(slip, key=lambda t: abs(t - args.g))}, not g = {args.g}")
if any(t > args.g * (1 + 1e-9) for t in stick):
    bad.append(f"a stick point carries {max(stick)} > g")
if any(t != 0 for t in apart):
    bad.append("a point out of contact carries tangential traction")
print(f"{len(stick)} stick points (largest |t_T| {max(stick, default=0):.6g}), {len(slip)} slip "
      f"points (|t_T| {min(slip, default=0):.6g} ... {max(slip, default=0):.6g}), g = {args.g}")

if s["friction_coefficient"] != 0 or s["friction_bound"] != args.g:
    bad.append(f"friction_coefficient {s['friction_coefficient']}, friction_bound {s['friction_bound']}")
limit = args.g * s["contact_area"]
if abs(s["friction_limit"] - limit) > 1e-12 * limit:
    bad.append(f"friction_limit {s['friction_limit']} is not g A = {limit}")
Q = math.hypot(s["tangential_force_x"], s["tangential_force_y"])
if Q > s["friction_limit"] * (1 + 1e-9):
    bad.append(f"Q = {Q} exceeds g A = {s['friction_limit']}")
for key, value in s.items():
    if isinstance(value, float) and not math.isfinite(value):
        bad.append(f"summary {key} = {value}")
print(f"Q/(g A) = {s['tangential_force_ratio']:.6f}, stick area {s['stick_area']:.6g}")
if args.full_slip and (stick or abs(s["tangential_force_ratio"] - 1) > 1e-3):
    bad.append(f"full slip expected: {len(stick)} stick points, Q/(g A) = {s['tangential_force_ratio']}")
if not args.full_slip and not (stick and slip):
    bad.append("partial slip expected: both stick and slip points")

for other in args.same_as:
    o = dualcontact.load_summary(other)
    for key in ("tangential_force_x", "total_force", "stick_area"):
        if abs(o[key] - s[key]) > 1e-6 * abs(s[key]):
            bad.append(f"{other}: {key} {o[key]} against {s[key]}")
    print(f"{o['scheme']}: the same Q, P and stick area ({o['iterations']} iterations)")
print("\n".join(bad) if bad else "Tresca's disc holds")
sys.exit(1 if bad else 0)
