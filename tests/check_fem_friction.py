#!/usr/bin/python3
"""Coulomb friction on a finite-element body (the primal form with the
block's compliance in all three components).

  check_fem_friction.py strip DIR
      plane strain (prm/cattaneo_strip.prm, nu near 0.5): partial slip, and
      the stick strip's half-width within a tenth of the contact half-width
      a of Cattaneo's c = a (1 - Q/(fP))^(1/2)
  check_fem_friction.py carter DIR
      plane-strain rolling (prm/carter_strip.prm, nu near 0.5): the stick
      strip at the leading edge, its half-width within a/10 of Carter's
      a' = a (1 - Q/(fP))^(1/2), slip over the trailing half, Carter's
      creepage -f (a - a')/R for the force found within 25 % of the given,
      the force carried from the leading edge within 12 % of Q of Carter's
      traction's (the normal within 5 % of P of Hertz's)
  check_fem_friction.py halfspace DIR HALFSPACE_DIR
      3D (prm/cattaneo_block.prm): partial slip, the tangential force within
      5 %, Q/(fP) within 10 % and the stick radius within 25 % of the
      half-space engine's on the same scene (the block is finite and coarse:
      its normal force is 10 % above the half-space's)

Both: stick + slip areas make the contact area, the friction fields are in
the volume files and the profile.
"""
import csv
import os
import sys
import dualcontact
from dualcontact.carter import carter_distribution_errors  # noqa: E402



mode, out = sys.argv[1], sys.argv[2]
s = dualcontact.load_summary(os.path.join(out, "summary.json"))
bad = []
print(f"Q/(fP) = {s['tangential_force_ratio']:.4g}, stick area {s['stick_area']:.4g}, slip area "
      f"{s['slip_area']:.4g}, stick radius {s['stick_radius']:.4g} (closed form "
      f"{s.get('cattaneo_mindlin_stick_radius', 'none')}), contact radius {s['contact_radius']:.4g}")
if abs(s["stick_area"] + s["slip_area"] - s["contact_area"]) > 1e-9 * s["contact_area"]:
    bad.append("stick + slip areas differ from the contact area")
if not (s["stick_area"] > 0 and s["slip_area"] > 0 and 0 < s["tangential_force_ratio"] < 1):
    bad.append("not a partial slip")
if mode == "strip":
    a = s["contact_radius"]
    if abs(s["stick_radius"] - s["cattaneo_mindlin_stick_radius"]) > 0.1 * a:
        bad.append(f"stick half-width {s['stick_radius']} more than a/10 from Cattaneo's "
                   f"{s['cattaneo_mindlin_stick_radius']}")
elif mode == "carter":
    # Rolling along -x1: the material enters the contact at its upstream
    # (leading) edge, the smallest x.
    a = s["contact_radius"]
    points = list(csv.DictReader(open(os.path.join(out, "surface_points.csv"))))
    xs = sorted(float(p["x"]) for p in points)
    h = min(b - a_ for a_, b in zip(xs, xs[1:]) if b - a_ > 1e-12)
    contact = [float(p["x"]) for p in points if p["status"] in ("1", "2")]
    stick = [float(p["x"]) for p in points if p["status"] == "1"]
    print(f"contact from {min(contact):.4g} to {max(contact):.4g}, stick from {min(stick):.4g} to "
          f"{max(stick):.4g} (node step {h:.4g}); Carter's creepage {s['carter_creepage']:.4g} for the "
          f"creepage given {s['longitudinal_creepage']:.4g}")
    if abs(s["stick_radius"] - s["cattaneo_mindlin_stick_radius"]) > 0.1 * a:
        bad.append(f"stick half-width {s['stick_radius']} more than a/10 from Carter's "
                   f"{s['cattaneo_mindlin_stick_radius']}")
    if min(stick) - min(contact) > 1.5 * h:
        bad.append("the stick strip does not start at the leading edge")
    if max(contact) - max(stick) < 0.5 * a:
        bad.append("no slip over the trailing half")
    if abs(s["carter_creepage"] / s["longitudinal_creepage"] - 1) > 0.25:
        bad.append(f"Carter's creepage {s['carter_creepage']} against {s['longitudinal_creepage']}")
    worst_q, worst_p = carter_distribution_errors(s, points)
    print(f"force carried from the leading edge against Carter's: worst {100 * worst_q:.2f} % of "
          f"Q (the normal against Hertz's: {100 * worst_p:.2f} % of P)")
    if worst_q > 0.12 or worst_p > 0.05:
        bad.append("the traction distribution is not Carter's")
elif mode == "halfspace":
    h = dualcontact.load_summary(os.path.join(sys.argv[3], "summary.json"))
    for key, tolerance in (("tangential_force_x", 0.05), ("tangential_force_ratio", 0.1),
                           ("stick_radius", 0.25)):
        difference = s[key] / h[key] - 1
        print(f"{key}: {s[key]:.6g} against the half-space's {h[key]:.6g}: {difference:+.3g} "
              f"(allowed +-{tolerance})")
        if abs(difference) > tolerance:
            bad.append(f"{key} {s[key]} against the half-space's {h[key]}")
else:
    bad.append(f"unknown mode {mode}")
vtu = open(os.path.join(out, "volume_00.0.vtu")).read()
for field in ("traction_t1", "traction_t2", "status"):
    if f'Name="{field}"' not in vtu:
        bad.append(f"volume_00.0.vtu lacks {field}")
header = next(csv.reader(open(os.path.join(out, "profile_final.csv"))))
for column in ("traction_t1", "u_t1"):
    if column not in header:
        bad.append(f"profile_final.csv lacks {column}")
print("\n".join("FAILED: " + b for b in bad) if bad else "as expected")
sys.exit(1 if bad else 0)
