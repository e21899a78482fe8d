#!/usr/bin/python3
"""What a contact engineer expects of a run's answers, each checked on its
output directory DIR:

  check_user_answers.py hertz-within DIR TOLERANCE
      contact radius, peak pressure and approach are Hertz's to the
      relative TOLERANCE (Hertz's for the scene's combined modulus);
  check_user_answers.py force-held DIR FORCE TOLERANCE
      total_force is FORCE to the relative TOLERANCE, after the tangential
      or rolling stage that moves the normal force (nu < 0.5);
  check_user_answers.py stick-means-no-slip DIR [full-slip]
      every point surface_points.csv reports sticking has no slip (below
      1e-3 of the largest), and with full-slip none sticks at all;
  check_user_answers.py vectors DIR
      surface.vti carries the traction and the slip as vectors, of the
      lengths of their contact-frame components (pressure, traction_t1,
      traction_t2; slip_t1, slip_t2), and the traction points into the
      body (x3 > 0) where the pressure is;
  check_user_answers.py pressure-not-tensile DIR
      no pressure written (volume .vtu pieces, profile_final.csv) is
      negative: the sign rule of doc/conventions.md.
"""
import csv
import glob
import math
import os
import sys
import dualcontact
from dualcontact import vtu as vtu_arrays


def hertz_within(d, tolerance):
    s = dualcontact.load_summary(os.path.join(d, "summary.json"))
    errors = {"contact radius": s["error_contact_radius"], "peak pressure": s["error_max_pressure"],
              "approach": s["depth"] / s["hertz_depth"] - 1}
    print(", ".join(f"{k} {v:+.3%}" for k, v in errors.items()) + " against Hertz")
    return [f"{k}: {v:+.3%} from Hertz" for k, v in errors.items() if abs(v) > float(tolerance)]


def force_held(d, force, tolerance):
    s = dualcontact.load_summary(os.path.join(d, "summary.json"))
    error = abs(s["total_force"] / float(force) - 1)
    print(f"total force {s['total_force']} against {force}: relative error {error:.3g}")
    return [] if error <= float(tolerance) else [f"the force was not held: error {error:.3g} > {tolerance}"]


def stick_means_no_slip(d, full_slip=None):
    rows = list(csv.DictReader(open(os.path.join(d, "surface_points.csv"))))
    slip = lambda r: math.hypot(float(r["slip_t1"]), float(r["slip_t2"]))  # noqa: E731
    largest = max(slip(r) for r in rows if r["status"] != "0")
    stick = [r for r in rows if r["status"] == "1"]
    sliding = [r for r in stick if slip(r) > 1e-3 * largest]
    print(f"{len(stick)} points stick, {len(sliding)} of them with a slip above 1e-3 of the largest, {largest:.3g}")
    bad = [f"{len(sliding)} points reported sticking slip (up to {max(slip(r) for r in sliding):.3g})"] if sliding else []
    if full_slip and stick:
        bad.append(f"full slip, but {len(stick)} points are reported sticking")
    return bad


def vectors(d):
    a = vtu_arrays.arrays(os.path.join(d, "surface.vti"))
    if "traction" not in a or "slip" not in a:
        return ["surface.vti lacks the traction or slip vector"]
    t, s, n = a["traction"], a["slip"], len(a["pressure"])
    worst, inward = 0., True
    for k in range(n):
        length = math.hypot(a["pressure"][k], a["traction_t1"][k], a["traction_t2"][k])
        worst = max(worst, abs(math.hypot(t[3 * k], t[3 * k + 1], t[3 * k + 2]) - length),
                    abs(math.hypot(s[3 * k], s[3 * k + 1], s[3 * k + 2]) - math.hypot(a["slip_t1"][k], a["slip_t2"][k])))
        inward &= a["pressure"][k] == 0 or t[3 * k + 2] > 0
    scale = max(a["pressure"])
    print(f"vectors against the frame components: largest difference {worst:.3g} (peak pressure {scale:.3g})")
    bad = [] if worst <= 1e-6 * scale else ["the vectors are not the frame components"]
    return bad + ([] if inward else ["a traction where the pressure is does not point into the body"])


def pressure_not_tensile(d):
    lowest = {}
    for piece in glob.glob(os.path.join(d, "volume_*.vtu")) + glob.glob(os.path.join(d, "surface*.vti")):
        lowest[os.path.basename(piece)] = min(vtu_arrays.arrays(piece)["pressure"])
    rows = list(csv.DictReader(open(os.path.join(d, "profile_final.csv"))))
    lowest["profile_final.csv"] = min(float(r["pressure"]) for r in rows)
    print("lowest pressure written: " + ", ".join(f"{k} {v:.3g}" for k, v in sorted(lowest.items())))
    if len(lowest) < 2:
        return ["no field file found"]
    return [f"{k}: pressure {v:.3g} < 0" for k, v in lowest.items() if v < 0]


checks = {"hertz-within": hertz_within, "force-held": force_held, "stick-means-no-slip": stick_means_no_slip,
          "pressure-not-tensile": pressure_not_tensile, "vectors": vectors}
bad = checks[sys.argv[1]](*sys.argv[2:])
print("\n".join(bad) if bad else "as a new user expects")
sys.exit(1 if bad else 0)
