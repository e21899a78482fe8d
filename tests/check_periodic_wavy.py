#!/usr/bin/python3
"""Westergaard's wavy surface on the periodic half-space (doc/verification.md):
a rigid stamp h = D (1 - cos(2 pi x / L)) on a period L pressed with the mean
pressure p; p* = pi E* D / L is the pressure of full contact.

  check_periodic_wavy.py full OUT SCENE
      p >= p*: the whole period is in contact, the pressure is
      p + p* cos(2 pi x / L) to rounding (a sampled Fourier mode is the
      spectral operator's eigenvector) and the mean gap is zero.
  check_periodic_wavy.py mean-gap OUT SCENE
      Loading/Mode = mean gap: the run's mean gap is the scene's Mean gap,
      and the scene under force control at the force found has the same
      mean gap, contact area and peak pressure.
  check_periodic_wavy.py partial OUT SCENE
      p < p*: contact on |x| < a, sin^2(pi a / L) = p / p*, peak pressure
      2 sqrt(p p*). The scene is rerun at M = 32 ... 256: the contact width
      is within a cell of 2a on every grid, the peak pressure converges to
      Westergaard's at rate 1.8 at least and the pressure profile (rms) at
      1.2 (its square-root edges); the run on 2 ranks gives the 1-rank
      answer.
"""
import math
import os
import sys

import dualcontact
from dualcontact.results import load_summary, read_table

mode, out, scene = sys.argv[1:4]


entries = dualcontact.scene_entries(scene)
G, nu = float(entries["Material/Shear modulus"]), float(entries["Material/Poisson ratio"])
side = float(entries["Body/Half-space/Grid side length"])
amplitude = float(entries["Stamp/Expression/Profile"].split("*")[0])
e_star = 2 * G / (1 - nu)  # E / (1 - nu^2) with E = 2 G (1 + nu)
p_star = math.pi * e_star * amplitude / side
bad = []


def profile(directory):
    rows = read_table(os.path.join(directory, "profile_final.csv"))
    return [r["x"] for r in rows], [r["pressure"] for r in rows]


if mode == "full":
    summary = load_summary(os.path.join(out, "summary.json"))
    mean = summary["total_force"] / side**2
    if not mean > p_star:
        bad.append(f"the mean pressure {mean} is not above p* = {p_star}: not a full-contact scene")
    x, p = profile(out)
    worst = max(abs(pk - (mean + p_star * math.cos(2 * math.pi * xk / side))) for xk, pk in zip(x, p))
    if worst > 1e-9 * p_star:
        bad.append(f"pressure off p + p* cos(2 pi x / L) by {worst / p_star:.3g} p*")
    if abs(summary["contact_area"] - side**2) > 1e-12 * side**2:
        bad.append(f"contact area {summary['contact_area']}, not the whole period {side**2}")
    if abs(summary["mean_gap"]) > 1e-10 * amplitude:
        bad.append(f"mean gap {summary['mean_gap']}, not 0 in full contact")
    if summary["half_space_boundary"] != "periodic":
        bad.append(f"half_space_boundary is {summary['half_space_boundary']!r}")
    if not bad:
        print(f"full contact: pressure within {worst / p_star:.2g} p* of Westergaard's, "
              f"{summary['iterations']} iterations")
elif mode == "mean-gap":
    held = load_summary(os.path.join(out, "summary.json"))
    target = float(entries["Loading/Mean gap"])
    if abs(held["mean_gap"] - target) > 1e-8 * amplitude:
        bad.append(f"mean gap {held['mean_gap']!r}, not the {target} asked for")
    if held["loading"] != "mean gap":
        bad.append(f"the run's loading is {held['loading']!r}")
    forced = dualcontact.run(scene, {"Loading/Mode": "force", "Loading/Force": repr(held["total_force"])}).summary
    for key, scale in (("mean_gap", amplitude), ("contact_area", side**2), ("max_pressure", p_star)):
        if abs(held[key] - forced[key]) > 1e-7 * scale:
            bad.append(f"{key}: {held[key]!r} by mean gap, {forced[key]!r} by the force it found")
    if not bad:
        print(f"mean gap {held['mean_gap']:.10g} held at force {held['total_force']:.10g}, "
              f"{held['load_steps']} load steps")
else:
    rows = []
    for m in (32, 64, 128, 256):
        run = dualcontact.run(scene, {"Body/Half-space/Grid cells per side": m})
        s = run.summary
        mean = s["total_force"] / side**2
        a = side / math.pi * math.asin(math.sqrt(mean / p_star))
        width_error = abs(s["contact_area"] / side - 2 * a) / (side / m)  # in cells
        peak = 2 * math.sqrt(mean * p_star)
        x, p = profile(run.directory)
        s2 = math.sin(math.pi * a / side) ** 2

        def westergaard(xk):
            inside = s2 - math.sin(math.pi * xk / side) ** 2
            return 2 * mean * math.cos(math.pi * xk / side) * math.sqrt(inside) / s2 if inside > 0 else 0.0

        rms = math.sqrt(sum((pk - westergaard(xk)) ** 2 for xk, pk in zip(x, p)) / len(x))
        rows.append((m, width_error, abs(s["max_pressure"] - peak) / peak, rms / peak, s["iterations"]))
    print(" M    width error [cells]   peak pressure error   profile rms error   iterations")
    for m, w, e, r, it in rows:
        print(f"{m:4d}  {w:10.3f}            {e:10.3e}            {r:10.3e}         {it}")
    for m, w, _, _, _ in rows:
        if w > 1.0:
            bad.append(f"M = {m}: the contact width is {w:.2f} cells off Westergaard's 2a")
    # Measured: rate 2.0 for the peak, 1.4 for the profile (its square-root edges).
    for column, name, least in ((2, "peak pressure", 1.8), (3, "profile", 1.2)):
        rate = math.log2(rows[0][column] / rows[-1][column]) / (len(rows) - 1)
        print(f"{name}: mean rate {rate:.2f} from M = 32 to 256")
        if not rate >= least:
            bad.append(f"the {name} error converges at rate {rate:.2f}, below {least}")
    one = load_summary(os.path.join(out, "summary.json"))
    two = dualcontact.run(scene, ranks=2).summary
    for key in ("total_force", "contact_area", "max_pressure", "mean_gap"):
        if abs(one[key] - two[key]) > 1e-10 * max(abs(one[key]), 1e-30):
            bad.append(f"{key}: {one[key]!r} on 1 rank, {two[key]!r} on 2")
    if one["iterations"] != two["iterations"]:
        bad.append(f"iterations: {one['iterations']} on 1 rank, {two['iterations']} on 2")

print("\n".join(bad) if bad else "Westergaard's wavy surface: all checks hold")
sys.exit(1 if bad else 0)
