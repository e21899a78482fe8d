#!/usr/bin/python3
"""Checks of steady-rolling runs (tests/cli/rolling_*.prm).

  kalker DIR x|y WITHIN       creep force within WITHIN (relative) of Kalker's
                              linear theory for the contact area found
  kalker-rate COARSE FINE R [x|y]
                              the fine run's error is below R times the coarse one's
                              (component x unless given)
  full-slip DIR               every contact point slips, F_x = -f P to 1e-3
  free DIR                    F_x ~ 0 at a creepage found, with a central stick
                              zone and slip at both ends of the rolling diameter
  outputs DIR                 the rolling files and fields, stick points do not
                              slip, slipping points slip against their traction
  creep-curve DC SCENE DIR    the creep curve from small creepage to full slip
                              (SCENE a longitudinal-creepage case, f a/R = 0.03):
                              |F_x|/(f P) rises with the creepage towards 1, the
                              stick zone shrinks, and full slip by xi R/(f a) = 1.5
"""
import csv
import math
import sys
import os
import subprocess
import dualcontact


def summary(d):
    return dualcontact.load_summary(f"{d}/summary.json")


def kalker_error(d, component):
    s = summary(d)
    return s[f"tangential_force_{component}"] / s[f"kalker_linear_force_{component}"] - 1


def points(d):
    with open(f"{d}/surface_points.csv") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def main(argv):
    what = argv[1]
    if what == "kalker":
        e = kalker_error(argv[2], argv[3])
        print(f"creep force {argv[3]}: {100 * e:+.3f} % from Kalker's linear theory")
        if not abs(e) < float(argv[4]):
            fail(f"more than {argv[4]} from Kalker")
    elif what == "kalker-rate":
        component = argv[5] if len(argv) > 5 else "x"
        coarse = abs(kalker_error(argv[2], component))
        fine = abs(kalker_error(argv[3], component))
        print(f"error {coarse:.3e} -> {fine:.3e}, ratio {fine / coarse:.3f}")
        if not fine < float(argv[4]) * coarse:
            fail("the error does not fall with the grid as it should")
    elif what == "full-slip":
        s = summary(argv[2])
        print(f"F_x/(f P) = {s['creep_force_ratio_x']}, stick area {s['stick_area']}")
        if not (abs(s["creep_force_ratio_x"] + 1) < 1e-3 and s["stick_area"] == 0):
            fail("not full slip at F_x = -f P")
    elif what == "free":
        s = summary(argv[2])
        ratio = abs(s["creep_force_ratio_x"])
        print(f"creepage {s['longitudinal_creepage']}, |F_x|/(f P) = {ratio}, "
              f"{s['creepage_updates']} steady states")
        if not (ratio < 1e-4 and s["longitudinal_creepage"] != 0 and s["creepage_updates"] >= 2):
            fail("free rolling did not find F_x = 0 at a nonzero creepage")
        row = sorted((p for p in points(argv[2]) if p["status"] > 0 and abs(p["y"]) < 0.05),
                     key=lambda p: p["x"])
        centre = min(row, key=lambda p: abs(p["x"]))
        pattern = "".join("S" if p["status"] == 1 else "X" for p in row)
        print("along the rolling diameter:", pattern)
        if not (centre["status"] == 1 and row[0]["status"] == 2 and row[-1]["status"] == 2):
            fail("expected stick at the centre and slip at both ends")
    elif what == "outputs":
        d = argv[2]
        for name, needed in (("profile_across.csv", "slip_t1"), ("profile_final.csv", "slip_t1"),
                             ("surface.vti", 'Name="slip_t1"')):
            if needed not in open(f"{d}/{name}").read():
                fail(f"{name} lacks {needed}")
        s = summary(d)
        f = s["friction_coefficient"]
        scale = max(math.hypot(p["slip_t1"], p["slip_t2"]) for p in points(d))
        worst_stick, worst_angle, n_slip = 0.0, 1.0, 0
        for p in points(d):
            slip = math.hypot(p["slip_t1"], p["slip_t2"])
            traction = math.hypot(p["traction_t1"], p["traction_t2"])
            if p["status"] == 1:
                worst_stick = max(worst_stick, slip / scale)
            elif p["status"] == 2 and slip > 1e-3 * scale:
                n_slip += 1
                cosine = (p["slip_t1"] * p["traction_t1"] + p["slip_t2"] * p["traction_t2"]) / (
                    slip * traction)
                worst_angle = min(worst_angle, -cosine)
                if abs(traction - f * p["pressure"]) > 1e-6 * f * p["pressure"]:
                    fail(f"slipping point at ({p['x']}, {p['y']}) is not on the friction disc")
        print(f"stick points slip at most {worst_stick:.2e} of the largest slip; "
              f"{n_slip} slipping points, traction against slip to cos >= {worst_angle:.6f}")
        if not (worst_stick < 1e-4 and worst_angle > 0.999 and n_slip > 0):
            fail("stick points slip, or the friction does not oppose the slip")
    elif what == "creep-curve":
        creep_curve(argv[2], argv[3], argv[4])
    else:
        fail(f"unknown check {what}")


def creep_curve(dc, scene, out):
    """Run SCENE at creepages xi = x f a/R and check the curve's shape."""
    ratios, sticks = [], []
    for x in (0.1, 0.25, 0.5, 0.75, 1.0, 1.5):
        d = os.path.join(out, f"x_{x}")
        cmd = [dc, "--output", d, "--set", f"Loading/Rolling/Longitudinal creepage={x * 0.03}",
               "--set", "Output/Write VTU=false", scene]
        if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
            fail(f"{' '.join(cmd)} failed")
        s = summary(d)
        ratios.append(-s["creep_force_ratio_x"])
        sticks.append(s["stick_area"] / s["contact_area"])
        print(f"xi R/(f a) = {x}: -F_x/(f P) = {ratios[-1]:.4f}, stick / contact area "
              f"{sticks[-1]:.3f}")
    if not all(0 < a < b <= 1 + 1e-9 for a, b in zip(ratios, ratios[1:])):
        fail("the creep force does not rise with the creepage towards f P")
    if not all(b < a for a, b in zip(sticks[:-1], sticks[1:-1])):
        fail("the stick zone does not shrink as the creepage grows")
    if not (sticks[-1] == 0 and ratios[-1] > 0.99):
        fail("not full slip at xi R/(f a) = 1.5")


main(sys.argv)
