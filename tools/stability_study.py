#!/usr/bin/python3
"""Stability at the extremes, measured (doc/stability.md draws on it).

  stability_study.py [BUILD_DIR]

1. The step rho at 0.25 ... 2 times the estimated stable limit 2/lambda_max,
   for each scheme that takes a step, on the half-space (the paper's ball,
   M = 32, primal) and on the FEM ball on a block (dual): iterations and
   how the run ended.
2. nu from 0 to 0.5: the half-space force, and the FEM force with degree 1
   and 2 on the ball on a block (volumetric locking shown; a remedy is not
   built yet).

Prints the tables as it goes and writes doc/stability_runs.md.
"""
import argparse
import json
import os
import platform
import subprocess
import tempfile
import summary_file  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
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
    return (summary_file.load(path) if os.path.exists(path) else None), status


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
              "(quarter model, the prm's mesh) with degree 1 and 2, and the ratio FEM / "
              "half-space.", "",
              "| nu | half-space | FEM Q1 | Q1 / half-space | FEM Q2 | Q2 / half-space |",
              "|---|---|---|---|---|---|"]
    for nu in (0.0, 0.3, 0.45, 0.49, 0.499):
        h, _ = run("ball_halfspace.prm", {"Material/Poisson ratio": nu, "Loading/Depth": 0.05,
                                          "Body/Half-space/Grid cells per side": 64})
        row = [f"{nu}", f"{h['total_force']:.5f}"]
        for degree in (1, 2):
            f, status = run("ball_block.prm", {"Material/Poisson ratio": nu,
                                               "Body/Finite element/Degree": degree,
                                               "Body/Finite element/Global refinements": 2,
                                               "Solver/Scheme": "conjugate gradient",
                                               "Output/Write VTU": "false"})
            row += ([f"{f['total_force']:.5f}", f"{f['total_force'] / h['total_force']:.3f}"]
                    if f else [OUTCOME.get(status, status), "-"])
        lines.append("| " + " | ".join(row) + " |")
        print(lines[-1], flush=True)
    h, _ = run("ball_halfspace.prm", {"Material/Poisson ratio": 0.5, "Loading/Depth": 0.05,
                                      "Body/Half-space/Grid cells per side": 64})
    lines += [f"| 0.5 | {h['total_force']:.5f} | refused (exit 2) | - | refused | - |", ""]


def main():
    global BUILD
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    BUILD = parser.parse_args().build
    lines = ["# Stability runs", "",
             f"Made by `tools/stability_study.py` on {platform.node()} "
             f"({os.cpu_count()} cores). Cells: how the run ended (iterations).", ""]
    step_table(lines)
    poisson_table(lines)
    with open(os.path.join(TOP, "doc", "stability_runs.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote doc/stability_runs.md")


if __name__ == "__main__":
    main()
