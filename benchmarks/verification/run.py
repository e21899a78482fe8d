#!/usr/bin/python3
"""Verification of the FEM engine against the half-space engine and Hertz.

  verify_fem.py [BUILD_DIR]

Runs the scenes below, writes benchmarks/verification/README.md (every number in it comes
from these runs) and the plots verification_*.png beside this script:
 1. a rigid ball pressed into a large block: FEM dual, FEM primal, the
    half-space engine with the same stamp and depth, and Hertz;
 2. finite bodies where the half-space answer is wrong: a thin layer on a
    rigid foundation, an elastic hemisphere on a rigid flat (curved S_c),
    and the imported gmsh plate with a hole.
"""
import os
import sys

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "build")
FE = "Body/Finite element/"


def run(scene, *settings):
    """prm/SCENE with "Entry=value" overrides: (summary, final profile)."""
    overrides = dict(item.split("=", 1) for item in settings)
    return study.run(BUILD, os.path.join(PRM, scene), overrides, profile=True)


def halfspace(stamp, radius, depth, side, cells):
    return run("ball_halfspace.prm", f"Stamp/Shape={stamp}", f"Stamp/Radius={radius}",
               f"Loading/Depth={depth}", f"Body/Half-space/Grid side length={side}",
               f"Body/Half-space/Grid cells per side={cells}", "Solver/Tolerance=1e-8")


def row(name, s, ref=None):
    cells = [name, f"{s['total_force']:.5f}", f"{s['max_pressure']:.4f}",
             f"{s['contact_radius']:.4f}"]
    if ref is not None:
        cells.append(f"{s['total_force'] / ref - 1:+.1%}")
    return "| " + " | ".join(cells) + " |"


def main():
    fine = [f"{FE}Global refinements=4", f"{FE}Local refinements=2", "Solver/Tolerance=1e-7"]
    dual, dual_p = run("ball_block.prm", "Contact/Algorithm=dual", *fine)
    primal, primal_p = run("ball_block.prm", "Contact/Algorithm=primal", *fine)
    hs, hs_p = halfspace("sphere", 1, 0.05, 1.0, 128)
    hertz_force = dual["hertz_total_force"]

    layer, _ = run("layer_on_foundation.prm")
    layer_hs, _ = halfspace("sphere", 1, 0.01, 0.5, 128)
    hemi, _ = run("hemisphere_on_flat.prm")
    hemi_fine, _ = run("hemisphere_on_flat.prm", f"{FE}Local refinements=3")
    plate, _ = run("gmsh_plate.prm")
    plate_hs, _ = halfspace("sphere", 1, 0.03, 1.0, 128)

    lines = [
        "# Verification: FEM against the half-space engine and Hertz",
        "",
        "Every number below is printed by `benchmarks/verification/run.py` (`make verify`), which "
        "runs the scenes named; the mesh-refinement and block-size series are in "
        "[benchmark_fem.md](benchmark_fem.md). Forces are positive magnitudes (x3 "
        "component on the body), contact radius = sqrt(area in contact / pi).",
        "",
        "## 1. A rigid ball pressed into a large block",
        "",
        "`prm/ball_block.prm` (sphere R = 1, delta = 0.05, block 4 x 4 x 2 fixed at "
        f"its base, quarter model) at global refinement 4 + 2 local levels "
        f"({dual['dofs']} dofs, {dual['contact_nodes']} contact nodes); the half-space "
        "engine with the same sphere and depth on a 128 x 128 grid of side 1.",
        "",
        "| solver | total force | max pressure | contact radius | force vs half-space |",
        "|---|---|---|---|---|",
        row("FEM dual (Section 2)", dual, hs["total_force"]),
        row("FEM primal (Section 1, implicit Green)", primal, hs["total_force"]),
        row("half-space engine", hs, hs["total_force"]),
        f"| Hertz (paraboloid) | {hertz_force:.5f} | {dual['hertz_max_pressure']:.4f} "
        f"| {dual['hertz_contact_radius']:.4f} | {hertz_force / hs['total_force'] - 1:+.1%} |",
        "",
        f"FEM dual and primal agree to {abs(dual['total_force'] / primal['total_force'] - 1):.1e} "
        "in force: they solve the same discrete problem (the two surface maps are exact "
        "inverses, tests/fem_operators.cc). The FEM block is stiffer than the half-space: "
        "it is finite and fixed at a depth of 9 contact radii. Its mesh (h = 1/32 near "
        "the contact: 2 / 2^4, halved twice) is coarser than the half-space grid "
        "(1/128), but the mesh error is the smaller part: the benchmark's refinement "
        "series moves the force by well under 1 %, while its block-size series shows "
        "the force falling towards the half-space value as the block grows.",
        "",
        "![pressure along the diameter](verification_ball_block.png)",
        "",
        "## 2. Finite bodies where the half-space answer is wrong",
        "",
        "| body | total force | max pressure | contact radius | force vs half-space |",
        "|---|---|---|---|---|",
        row("layer 0.2 thick on a rigid foundation (FEM)", layer, layer_hs["total_force"]),
        row("  the half-space with the same ball and depth", layer_hs, layer_hs["total_force"]),
        row("gmsh plate with a hole, 1.2 thick (FEM)", plate, plate_hs["total_force"]),
        row("  the half-space with the same ball and depth", plate_hs, plate_hs["total_force"]),
        "",
        "The layer (`prm/layer_on_foundation.prm`: thickness 0.2 = 2 Hertz radii) carries "
        f"{layer['total_force'] / layer_hs['total_force'] - 1:+.0%} more force than the "
        "half-space at the same indentation: the foundation stiffens it, as expected "
        "for a layer whose thickness is comparable with the contact size.",
        "",
        "Hemisphere on a rigid flat (`prm/hemisphere_on_flat.prm`, R = 1, delta = 0.02, "
        "curved S_c with the normal displacement prescribed along the mesh normal), "
        "against Hertz with the body's radius:",
        "",
        "| mesh | dofs | total force | Hertz | max pressure | Hertz | contact radius | Hertz |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, s in (("2 local levels", hemi), ("3 local levels", hemi_fine)):
        lines.append(f"| {name} | {s['dofs']} | {s['total_force']:.5f} | {s['hertz_total_force']:.5f} "
                     f"| {s['max_pressure']:.4f} | {s['hertz_max_pressure']:.4f} "
                     f"| {s['contact_radius']:.4f} | {s['hertz_contact_radius']:.4f} |")
    lines += ["",
              "With one more level the contact radius moves from "
              f"{hemi['contact_radius'] / hemi['hertz_contact_radius'] - 1:+.0%} to "
              f"{hemi_fine['contact_radius'] / hemi_fine['hertz_contact_radius'] - 1:+.0%} "
              "of Hertz's (it is read from the nodes in contact, so it converges with "
              "the surface mesh), and the force settles "
              f"{hemi_fine['total_force'] / hemi_fine['hertz_total_force'] - 1:+.0%} above "
              "Hertz: a hemisphere fixed on its flat face, at a distance R from the "
              "contact, is no half-space either.", ""]
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for prof, label, style in ((dual_p, "FEM dual", "k-"), (primal_p, "FEM primal", "b--"),
                               (hs_p, "half-space engine", "r:")):
        xs = [float(r["x"]) for r in prof]
        ax.plot(xs, [float(r["pressure"]) for r in prof], style, label=label)
    xs = [float(r["x"]) for r in hs_p]
    ax.plot(xs, [float(r["hertz_pressure"]) for r in hs_p], "g-.", label="Hertz")
    ax.set_xlim(-0.05, 0.35)
    ax.set_xlabel("x (along the diameter)")
    ax.set_ylabel("contact pressure")
    ax.legend()
    ax.set_title("Ball on block: pressure along the diameter")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "verification_ball_block.png"), dpi=120)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
