#!/usr/bin/python3
"""Stability at the extremes, measured (benchmarks/stability/README.md draws on it).

  stability_study.py [BUILD_DIR] [--part steps|extremes]

1. The step rho at 0.25 ... 2 times the estimated stable limit 2/lambda_max,
   for each scheme that takes a step, on the half-space (the paper's ball,
   M = 32, primal) and on the FEM ball on a block (dual): iterations and
   how the run ended.
2. nu from 0 to 0.5: the half-space force, and the FEM force with degree 1
   (full and mean-dilatation volumetric term) and 2 on the ball on a block.
   Parts 1 and 2 (--part steps, the default) write benchmarks/stability/runs.md.
3. --part extremes writes benchmarks/stability/extremes.md: the depth from far
   below one cell to past the grid's or S_c's edge, on both engines; grids
   from very coarse to very fine; the largest eigenvalue of each operator
   against h; the flat punch, whose force converges while its edge
   pressure cannot.
4. --part spectrum writes benchmarks/stability/spectrum.md: both extreme
   eigenvalues (Lanczos, Output/Spectrum steps) of [B], and of the FEM
   stiffness and compliance on S_c, against h, on the whole surface and on
   the points that move at the solution, with their condition numbers.
5. --part friction writes benchmarks/stability/friction.md: Coulomb's f from 0
   to 1e8 on the Cattaneo-Mindlin scene (nu = 0.5 and 0.3), and steady
   rolling at creepages from 0 to far past full slip: how each run ended,
   its iterations, the forces and the stick share.

Prints the tables as it goes.
"""
import argparse
import os
import platform
import subprocess
import tempfile
import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
FRACTIONS = (0.25, 0.5, 0.75, 0.95, 1.05, 1.5, 2.0)
OUTCOME = {0: "converged", 3: "iteration cap", 4: "diverged"}


def run(scene, settings):
    """Run prm/SCENE with overrides; (summary or None, exit status)."""
    out = tempfile.mkdtemp()
    cmd = [os.path.join(BUILD, "dualcontact"), "--output", out]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    cmd.append(os.path.join(TOP, "prm", scene))
    status = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    path = os.path.join(out, "summary.json")
    return (dualcontact.load_summary(path) if os.path.exists(path) else None), status


def step_table(lines):
    lines += ["## The step against the estimated stable limit", "",
              "rho = fraction x (the scheme's factor) x 2/lambda_max, lambda_max by "
              "power iteration on the whole surface (+2 %).", "",
              "| body | scheme | " + " | ".join(f"{f}" for f in FRACTIONS) + " |",
              "|" + "---|" * (2 + len(FRACTIONS))]
    cases = [("half-space M = 32, primal", "ball_halfspace.prm",
              {"Body/Half-space/Grid cells per side": 32}),
             ("FEM ball on block, dual", "ball_block.prm", {"Output/Write VTU": "false"})]
    for body, scene, base in cases:
        for scheme in ("first order", "accelerated", "anderson"):
            cells = []
            for f in FRACTIONS:
                s, status = run(scene, dict(base, **{"Solver/Scheme": scheme,
                                                     "Solver/Step size": f,
                                                     "Solver/Maximum iterations": 3000}))
                its = s["iterations"] if s else "-"
                cells.append(f"{OUTCOME.get(status, status)} ({its})")
            lines.append(f"| {body} | {scheme} | " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
    lines.append("")


def poisson_table(lines):
    lines += ["## nu towards incompressibility", "",
              "The ball R = 1 at delta = 0.05 (ball_block.prm's scene): "
              "total force on the half-space (M = 64, side 1) and on the FEM block "
              "(quarter model, the prm's mesh with 2 global refinements) with degree 1, "
              "degree 1 with the volumetric term on the cell-mean divergence (B-bar, "
              "`Volumetric strain = mean dilatation`) and degree 2, and each ratio FEM / "
              "half-space.", "",
              "| nu | half-space | FEM Q1 | Q1 / half-space | Q1 B-bar | B-bar / half-space "
              "| FEM Q2 | Q2 / half-space |",
              "|---|---|---|---|---|---|---|---|"]
    for nu in (0.0, 0.3, 0.45, 0.49, 0.499, 0.4999):
        h, _ = run("ball_halfspace.prm", {"Material/Poisson ratio": nu, "Loading/Depth": 0.05,
                                          "Body/Half-space/Grid cells per side": 64})
        row = [f"{nu}", f"{h['total_force']:.5f}"]
        for degree, volumetric in ((1, "full"), (1, "mean dilatation"), (2, "full")):
            f, status = run("ball_block.prm", {"Material/Poisson ratio": nu,
                                               "Body/Finite element/Degree": degree,
                                               "Body/Finite element/Volumetric strain": volumetric,
                                               "Body/Finite element/Global refinements": 2,
                                               "Solver/Scheme": "conjugate gradient",
                                               "Output/Write VTU": "false"})
            row += ([f"{f['total_force']:.5f}", f"{f['total_force'] / h['total_force']:.3f}"]
                    if f else [OUTCOME.get(status, status), "-"])
        lines.append("| " + " | ".join(row) + " |")
        print(lines[-1], flush=True)
    h, _ = run("ball_halfspace.prm", {"Material/Poisson ratio": 0.5, "Loading/Depth": 0.05,
                                      "Body/Half-space/Grid cells per side": 64})
    lines += [f"| 0.5 | {h['total_force']:.5f} | refused (exit 2) | - | refused | - | refused | - |", ""]


def warnings_of(summary):
    return ", ".join(w["code"] for w in summary.get("warnings", [])) or "-"


def depth_table(lines):
    lines += ["## The depth from below one cell to past the edge", "",
              "The ball R = 1. Half-space: M = 32 on a side of 1 (cell 1/32); FEM: "
              "ball_block.prm (cell 1/16 where it is refined). a_H = sqrt(R delta) is "
              "Hertz's contact radius, the contact radius sqrt(area / pi) of the "
              "cells or nodes in contact; the warnings are summary.json's codes.", "",
              "| engine | depth | a_H / cell | outcome | contact radius / cell | F / F_Hertz | warnings |",
              "|---|---|---|---|---|---|---|"]
    cases = [("half-space", "ball_halfspace.prm", {"Body/Half-space/Grid cells per side": 32}, 1 / 32,
              (1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1627, 0.5, 2.0)),
             ("FEM", "ball_block.prm", {"Output/Write VTU": "false"}, 2 / 2 ** 5,
              (1e-4, 1e-3, 0.01, 0.05, 0.1)),
             ("FEM, block 0.6 wide", "ball_block.prm",
              {"Output/Write VTU": "false", "Body/Finite element/Block/Width": 0.6}, 2 / 2 ** 5,
              (0.05, 0.1))]
    for engine, scene, base, cell, depths in cases:
        for depth in depths:
            s, status = run(scene, dict(base, **{"Loading/Depth": depth, "Solver/Maximum iterations": 20000}))
            if not s:
                lines.append(f"| {engine} | {depth:g} | {(depth ** 0.5) / cell:.3g} | "
                             f"{OUTCOME.get(status, status)} | - | - | - |")
            else:
                ratio = s["total_force"] / s["hertz_total_force"] if s.get("hertz_total_force") else float("nan")
                lines.append(f"| {engine} | {depth:g} | {(depth ** 0.5) / cell:.3g} | "
                             f"{OUTCOME.get(status, status)} ({s['iterations']}) | "
                             f"{s['contact_radius'] / cell:.3g} | "
                             f"{ratio:.4f} | {warnings_of(s)} |")
            print(lines[-1], flush=True)
    lines.append("")


def grid_table(lines):
    lines += ["## Very coarse to very fine grids", "",
              "The paper's ball at delta = 0.1627 on the half-space, side 1: the force "
              "against Hertz (the paraboloid), iterations, and the largest eigenvalue of "
              "[B] from the step estimate (lambda_max = 1.8 / rho with the step 0.9 of "
              "the limit). [B]'s entries scale like h / G, its row sums like the "
              "side / G: lambda_max tends to a constant as h -> 0 while the smallest "
              "eigenvalue falls like h, so the condition number grows like M.", "",
              "| M | cells per contact radius | outcome | F / F_Hertz - 1 | lambda_max of [B] |",
              "|---|---|---|---|---|"]
    for m in (4, 8, 16, 32, 64, 128, 256):
        s, status = run("ball_halfspace.prm", {"Body/Half-space/Grid cells per side": m,
                                               "Solver/Maximum iterations": 50000,
                                               "Output/Write VTU": "false"})
        if s:
            lines.append(f"| {m} | {0.4034 * m:.3g} | {OUTCOME.get(status, status)} ({s['iterations']}) | "
                         f"{s['error_total_force']:+.4f} | {1.8 / s['step_size']:.4g} |")
        else:
            lines.append(f"| {m} | {0.4034 * m:.3g} | {OUTCOME.get(status, status)} | - | - |")
        print(lines[-1], flush=True)
    lines += ["", "The FEM dual's operator (the Dirichlet-to-Neumann map on S_c) against the "
              "mesh, ball_block.prm with 2 local refinements: its largest eigenvalue grows "
              "like 1/h (lambda_max = 1.8 / rho, rho in L/S), which is why the dual's "
              "stable step shrinks with h (issue 8).", "",
              "| global refinements | contact nodes | lambda_max | outcome |", "|---|---|---|---|"]
    for refinements in (1, 2, 3, 4):
        s, status = run("ball_block.prm", {"Body/Finite element/Global refinements": refinements,
                                           "Output/Write VTU": "false"})
        if s:
            lines.append(f"| {refinements} | {s['contact_nodes']} | {1.8 / s['step_size']:.4g} | "
                         f"{OUTCOME.get(status, status)} ({s['iterations']}) |")
        print(lines[-1], flush=True)
    lines.append("")


def punch_table(lines):
    lines += ["## The flat punch", "",
              "prm/flat_punch.prm (radius a = 0.3, depth 0.01, side 0.8): the force "
              "converges to 2 a E* delta as M grows, the largest pressure cannot: the "
              "exact pressure p = F / (2 pi a sqrt(a^2 - r^2)) is infinite at the edge, "
              "and the edge cells' value grows like sqrt(M).", "",
              "| M | F / F_exact - 1 | max pressure / mean pressure | outcome |", "|---|---|---|---|"]
    for m in (16, 32, 64, 128, 256):
        s, status = run("flat_punch.prm", {"Body/Half-space/Grid cells per side": m,
                                           "Solver/Maximum iterations": 50000,
                                           "Output/Write VTU": "false"})
        if s:
            mean = s["total_force"] / (3.141592653589793 * 0.3 ** 2)
            lines.append(f"| {m} | {s['total_force'] / s['closed_form_total_force'] - 1:+.4f} | "
                         f"{s['max_pressure'] / mean:.3f} | {OUTCOME.get(status, status)} ({s['iterations']}) |")
        print(lines[-1], flush=True)
    lines.append("")


def spectrum_row(label, summary, status, first_cells):
    if not summary:
        return f"| {label} | {OUTCOME.get(status, status)} |" + " - |" * 7
    s = summary
    return (f"| {label} | {first_cells} | {s['lambda_min']:.4g} | {s['lambda_max']:.4g} | "
            f"{s['condition_number']:.4g} | {s['moving_points']} | {s['moving_lambda_min']:.4g} | "
            f"{s['moving_lambda_max']:.4g} | {s['moving_condition_number']:.4g} |")


def spectrum():
    lines = ["# The spectrum against h", "",
             f"Made by `benchmarks/stability/run.py --part spectrum` on {platform.node()} "
             f"({os.cpu_count()} cores). Extreme eigenvalues of the iteration's linear part "
             "by Lanczos with full reorthogonalization (`Output/Spectrum steps`), on the whole "
             "surface and on the points that move at the solution (in contact for the "
             "primal, out of contact for the dual). Lanczos finds lambda_max within a few "
             "tens of steps; lambda_min from inside, so a condition number here is a lower "
             "bound (exact when the steps reach the number of points).", "",
             "## The half-space [B] (compliance, primal)", "",
             "The paper's ball at delta = 0.1627, side 1, 200 Lanczos steps.", "",
             "| M | h | lambda_min | lambda_max | condition | points in contact | lambda_min there "
             "| lambda_max there | condition there |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m in (8, 16, 32, 64, 128, 256):
        s, status = run("ball_halfspace.prm", {"Body/Half-space/Grid cells per side": m,
                                               "Solver/Scheme": "conjugate gradient",
                                               "Output/Spectrum steps": 200,
                                               "Output/Write VTU": "false"})
        lines.append(spectrum_row(m, s, status, f"{1 / m:.4g}"))
        print(lines[-1], flush=True)
    lines += ["", "## The FEM ball on a block: stiffness (dual) and compliance (primal) on S_c", "",
              "ball_block.prm (Q1, 2 local refinements), 80 Lanczos steps; h is the cell "
              "size where the mesh is refined. The dual's linear part is the stiffness "
              "(Dirichlet-to-Neumann map) on S_c, in S/L; the primal's the compliance, in L/S.",
              "", "| form, global refinements | h | lambda_min | lambda_max | condition | moving "
              "points | lambda_min there | lambda_max there | condition there |",
              "|---|---|---|---|---|---|---|---|---|"]
    for algorithm in ("dual", "primal"):
        for refinements in (1, 2, 3, 4):
            s, status = run("ball_block.prm", {"Body/Finite element/Global refinements": refinements,
                                               "Contact/Algorithm": algorithm,
                                               "Solver/Scheme": "conjugate gradient",
                                               "Output/Spectrum steps": 80,
                                               "Output/Write VTU": "false"})
            lines.append(spectrum_row(f"{algorithm}, {refinements}", s, status,
                                      f"{2 / 2 ** (refinements + 2):.4g}"))
            print(lines[-1], flush=True)
    lines.append("")
    with open(os.path.join(HERE, "spectrum.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/stability/spectrum.md")


def friction_table(lines):
    lines += ["## Coulomb's f from 0 to 1e8 (static tangential loading)", "",
              "prm/cattaneo_mindlin.prm (paraboloid R = 1, delta = 0.09, a tangential shift "
              "0.01 after the normal load, M = 64), primal, Anderson. Against the frictionless "
              "run of the same scene: the normal force. While f P is below the tangential force "
              "that full stick needs (the f = 1e8 row's F_x), the contact slips whole and "
              "|F_x| = f P; above it a stick zone grows to fill the contact.", "",
              "| nu | f | outcome | F_z / frictionless - 1 | F_x | F_x / (f P) | stick / contact area |",
              "|---|---|---|---|---|---|---|"]
    for nu in (0.5, 0.3):
        free, _ = run("cattaneo_mindlin.prm", {"Material/Poisson ratio": nu,
                                               "Contact/Law": "frictionless",
                                               "Loading/Tangential shift x1": 0,
                                               "Output/Write VTU": "false"})
        for f in (0, 1e-8, 1e-4, 0.01, 0.2, 1, 100, 1e8):
            s, status = run("cattaneo_mindlin.prm", {"Material/Poisson ratio": nu,
                                                     "Contact/Coulomb/Friction coefficient": f,
                                                     "Solver/Maximum iterations": 20000,
                                                     "Output/Write VTU": "false"})
            if not s:
                lines.append(f"| {nu} | {f:g} | {OUTCOME.get(status, status)} | - | - | - | - |")
                continue
            ratio = s["tangential_force_x"] / (f * s["total_force"]) if f > 0 else 0
            stick = s["stick_area"] / max(s["contact_area"], 1e-300)
            lines.append(f"| {nu} | {f:g} | {OUTCOME.get(status, status)} ({s['iterations']}) | "
                         f"{s['total_force'] / free['total_force'] - 1:+.2e} | "
                         f"{s['tangential_force_x']:+.5g} | {ratio:+.4f} | {stick:.3f} |")
            print(lines[-1], flush=True)
    lines += ["", "## Rolling from zero creepage to far past full slip", "",
              "tests/cli/rolling_kalker_linear_32.prm (nu = 0.5, a = 0.1 R, f = 0.3, M = 32), "
              "the longitudinal creepage xi against the full-slip scale f a / R = 0.03, up "
              "to xi = 1, the largest the entry takes.", "",
              "| xi R / (f a) | outcome | F_x / (f P) | stick / contact area |", "|---|---|---|---|"]
    scene = os.path.join(TOP, "tests", "cli", "rolling_kalker_linear_32.prm")
    # The creepage entry takes |xi| <= 1: 1 / 0.03 is the farthest past full slip.
    for x in (0, 1e-6, 1e-3, 0.1, 1, 3, 10, 1 / 0.03):
        s, status = run(scene, {"Loading/Rolling/Longitudinal creepage": x * 0.03,
                                "Solver/Maximum iterations": 20000, "Output/Write VTU": "false"})
        if not s:
            lines.append(f"| {x:.4g} | {OUTCOME.get(status, status)} | - | - |")
            continue
        stick = s["stick_area"] / max(s["contact_area"], 1e-300)
        lines.append(f"| {x:.4g} | {OUTCOME.get(status, status)} ({s['iterations']}) | "
                     f"{s['creep_force_ratio_x']:+.4f} | {stick:.3f} |")
        print(lines[-1], flush=True)
    lines.append("")


def friction():
    lines = ["# Friction and rolling at the extremes", "",
             f"Made by `benchmarks/stability/run.py --part friction` on {platform.node()} "
             f"({os.cpu_count()} cores).", ""]
    friction_table(lines)
    with open(os.path.join(HERE, "friction.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/stability/friction.md")


def extremes():
    lines = ["# Stability at the extremes", "",
             f"Made by `benchmarks/stability/run.py --part extremes` on {platform.node()} "
             f"({os.cpu_count()} cores).", ""]
    depth_table(lines)
    grid_table(lines)
    punch_table(lines)
    with open(os.path.join(HERE, "extremes.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/stability/extremes.md")


def main():
    global BUILD
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--part", choices=("steps", "extremes", "spectrum", "friction"), default="steps")
    arguments = parser.parse_args()
    BUILD = arguments.build
    if arguments.part == "extremes":
        extremes()
        return
    if arguments.part == "spectrum":
        spectrum()
        return
    if arguments.part == "friction":
        friction()
        return
    lines = ["# Stability runs", "",
             f"Made by `benchmarks/stability/run.py` on {platform.node()} "
             f"({os.cpu_count()} cores). Cells: how the run ended (iterations).", ""]
    step_table(lines)
    poisson_table(lines)
    with open(os.path.join(HERE, "runs.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/stability/runs.md")


if __name__ == "__main__":
    main()
