#!/usr/bin/python3
"""The effect of nu < 0.5 on Cattaneo-Mindlin, measured on the half-space.

  cattaneo_poisson_study.py [BUILD_DIR] [--cells 64] [--check]

prm/cattaneo_mindlin.prm (a rigid paraboloid R = 1 pressed 0.09, f = 0.2),
run at nu = 0.5 ... 0 twice: under the normal load alone, and shifted by
0.01 along x1 after it. At nu = 0.5 the normal and tangential problems do
not couple and the answer is Cattaneo-Mindlin's; below, the pressure pulls
the surface inwards by (1 - 2 nu)/(4 pi G) times its radial integral, the
stamp holds the points it touches, and friction resists (doc/friction.md,
"Poisson's ratio below 0.5").

Prints the table as it goes and writes benchmarks/cattaneo_poisson/README.md and
benchmarks/cattaneo_poisson/cattaneo_poisson_traction.png. With --check it writes nothing
and exits 1 unless what doc/friction.md claims of the measurement holds:
  - at nu = 0.5 the normal load alone leaves no tangential traction and
    every contact point sticking;
  - below, an annulus at the edge slips under the normal load alone, its
    traction f |p| pointing outwards (the stamp holds the surface back from
    moving in), and the stick radius falls as nu falls;
  - after the shift, the stick radius falls as nu falls, below Mindlin's
    a (1 - Q/(fP))^(1/3) for the force found;
  - friction stiffens the contact: the normal force is above the
    frictionless Hertz value, more so as nu falls.
"""
import argparse
import os
import platform
import sys

import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
SCENE = os.path.join(TOP, "prm", "cattaneo_mindlin.prm")
SHIFT = 0.01
SHEAR_MODULUS = 1.0  # set on every run, so Mindlin's compliance below uses the runs' G
POISSON_RATIOS = (0.5, 0.4, 0.3, 0.2, 0.1, 0.0)


def run(build, nu, shift, cells):
    """One run; its flat summary and its profile along x1 (x, pressure, traction_t1)."""
    os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
    try:
        result = dualcontact.run(SCENE, {"Output/Write VTU": False, "Material/Poisson ratio": nu,
                                         "Material/Shear modulus": SHEAR_MODULUS,
                                         "Loading/Tangential shift x1": shift,
                                         "Body/Half-space/Grid cells per side": cells})
    except dualcontact.RunError as failure:
        sys.exit(f"{SCENE} at nu = {nu}, M = {cells} failed: {failure}")
    return result.summary, result.table("profile_final.csv")


def mindlin_ratio(s, nu, shift):
    """Mindlin's Q/(fP) for the shift, from his compliance with the measured a, P."""
    f, P, a, G = s["friction_coefficient"], s["total_force"], s["contact_radius"], SHEAR_MODULUS
    inner = 1 - 16 * G * a * shift / (3 * f * P * (2 - nu))
    return 1 - max(inner, 0) ** 1.5


def outward_slip(profile, f):
    """Along the x1 axis, the points where |q| = f |p|: is q outwards at each?

    On an even grid the profile's line x2 = 0 runs between two rows of cells
    and averages them, whose radial directions differ by a little: 2 %."""
    slipping = [r for r in profile if r["pressure"] != 0 and r["x"] != 0
                and abs(r["traction_t1"]) > 0.98 * f * abs(r["pressure"])]
    return slipping, all(r["traction_t1"] * r["x"] > 0 for r in slipping)


def measure(build, cells, poisson_ratios=POISSON_RATIOS):
    rows = []
    for nu in poisson_ratios:
        alone, profile_alone = run(build, nu, 0, cells)
        shifted, profile_shifted = run(build, nu, SHIFT, cells)
        a = alone["contact_radius"]
        slipping, outward = outward_slip(profile_alone, alone["friction_coefficient"])
        row = {
            "nu": nu,
            "force_ratio": alone["total_force"] / alone["hertz_total_force"],
            "radius_ratio": a / alone["hertz_contact_radius"],
            "alone_q": abs(alone["tangential_force_x"]) / alone["total_force"],
            "alone_stick": alone["stick_radius"] / a,
            "alone_slip_fraction": alone["slip_area"] / (alone["slip_area"] + alone["stick_area"]),
            "alone_slip_on_axis": len(slipping),
            "alone_outward": outward,
            "alone_max_traction": max(abs(r["traction_t1"]) for r in profile_alone),
            "ratio": shifted["tangential_force_ratio"],
            "mindlin_ratio": mindlin_ratio(shifted, nu, SHIFT),
            "stick": shifted["stick_radius"] / shifted["contact_radius"],
            "mindlin_stick": shifted["cattaneo_mindlin_stick_radius"] / shifted["contact_radius"],
            "profile": profile_shifted,
            "p0": max(abs(r["pressure"]) for r in profile_shifted),
            "f": shifted["friction_coefficient"],
        }
        print(f"nu = {nu:.1f}: P/P_Hertz {row['force_ratio']:.4f}, normal load alone "
              f"c/a {row['alone_stick']:.3f} (slip {row['alone_slip_fraction']:.3f} of the "
              f"area); shifted Q/(fP) {row['ratio']:.4f} (Mindlin {row['mindlin_ratio']:.4f}), "
              f"c/a {row['stick']:.3f} (Mindlin {row['mindlin_stick']:.3f})", flush=True)
        rows.append(row)
    return rows


def check(rows):
    """The claims of doc/friction.md; a list of the ones that fail."""
    failed = []
    half, coupled = rows[0], rows[1:]
    if not (half["alone_max_traction"] < 1e-12 and half["alone_slip_fraction"] == 0):
        failed.append("nu = 0.5: the normal load alone should leave no tangential traction")
    for r in coupled:
        if not (r["alone_slip_on_axis"] >= 2 and r["alone_outward"]):
            failed.append(f"nu = {r['nu']}: no outward-slipping annulus under the normal load")
    # Below nu = 0.2 the stick zone under the normal load alone is a cell or
    # two across on the coarse grid, too small to order.
    resolved = [r for r in rows if r["nu"] >= 0.2]
    for name, among in (("alone_stick", resolved), ("stick", rows), ("force_ratio", rows)):
        values = [r[name] for r in among]
        rising = name == "force_ratio"
        ordered = all((b > a) if rising else (b < a) for a, b in zip(values, values[1:]))
        if not ordered:
            failed.append(f"{name} is not monotone in nu: {values}")
    for r in coupled:
        if not r["stick"] < r["mindlin_stick"]:
            failed.append(f"nu = {r['nu']}: stick radius not below Mindlin's")
    if not half["force_ratio"] < 1.002:
        failed.append("nu = 0.5: the normal force should be Hertz's (no coupling)")
    return failed


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for r in rows:
        a = max(abs(p["x"]) for p in r["profile"] if p["pressure"] != 0)
        xs = [p["x"] / a for p in r["profile"] if abs(p["x"]) <= 1.2 * a]
        qs = [p["traction_t1"] / (r["f"] * r["p0"]) for p in r["profile"] if abs(p["x"]) <= 1.2 * a]
        ax.plot(xs, qs, marker=".", label=f"nu = {r['nu']:.1f}")
    ax.set_xlabel("x1 / a")
    ax.set_ylabel("q1 / (f p0)")
    ax.set_title(f"Tangential traction along x1 after a shift of {SHIFT}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def grid_rows(build, nu=0.3):
    """The coupled case on three grids: how much of the table is the grid's."""
    rows = []
    for cells in (32, 64, 128):
        print(f"M = {cells}:", end=" ")
        rows.append(dict(measure(build, cells, (nu,))[0], cells=cells))
    return rows


def write_report(rows, grids, cells, path):
    lines = ["# Cattaneo-Mindlin at nu < 0.5, on the half-space", "",
             f"Made by `benchmarks/cattaneo_poisson/run.py` on {platform.node()}: "
             f"prm/cattaneo_mindlin.prm (paraboloid R = 1 pressed 0.09, f = 0.2, G = 1), "
             f"M = {cells} over a side of 1, at each nu under the normal load alone and "
             f"after a shift of {SHIFT} along x1. doc/friction.md reads it.", "",
             "| nu | P / P_Hertz | normal load alone: c / a | slipping fraction of the area "
             "| shifted: Q/(fP) | Mindlin's Q/(fP) for the shift | c / a "
             "| Mindlin's (1 - Q/(fP))^(1/3) |",
             "|" + "---|" * 8]
    for r in rows:
        lines.append(f"| {r['nu']:.1f} | {r['force_ratio']:.4f} | {r['alone_stick']:.3f} "
                     f"| {r['alone_slip_fraction']:.3f} | {r['ratio']:.4f} "
                     f"| {r['mindlin_ratio']:.4f} | {r['stick']:.3f} | {r['mindlin_stick']:.3f} |")
    lines += ["", f"The nu = {grids[0]['nu']} row on three grids (the side fixed, "
              "so the cell halves):", "",
              "| M | cells per contact radius | normal load alone: c / a | shifted: Q/(fP) "
              "| c / a |", "|---|---|---|---|---|"]
    for g in grids:
        lines.append(f"| {g['cells']} | {0.3 * g['cells']:.1f} | {g['alone_stick']:.3f} "
                     f"| {g['ratio']:.4f} | {g['stick']:.3f} |")
    lines += ["", "c is the stick radius (the largest distance of a sticking point from the "
              "centre), a the contact radius found; Mindlin's columns are his uncoupled "
              "formulas with the measured a and P. Figure: "
              "`benchmarks/cattaneo_poisson/cattaneo_poisson_traction.png` (the tangential traction along "
              "x1 after the shift).", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--cells", type=int, default=64)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    rows = measure(args.build, args.cells)
    if args.check:
        failed = check(rows)
        for message in failed:
            print("FAIL:", message)
        sys.exit(1 if failed else 0)
    grids = grid_rows(args.build)
    write_report(rows, grids, args.cells, os.path.join(HERE, "README.md"))
    plot(rows, os.path.join(HERE, "cattaneo_poisson_traction.png"))
    print("wrote benchmarks/cattaneo_poisson/README.md and benchmarks/cattaneo_poisson/cattaneo_poisson_traction.png")


if __name__ == "__main__":
    main()
