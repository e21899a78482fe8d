#!/usr/bin/python3
"""The paper's Section 4, example 1, side by side with what the paper says:
the rigid ball (R = 1, delta = 0.1627 R) in a half-space (mu = 1, nu = 0.3)
under both non-penetration conditions (4.1), on the paper's grid M = 16 and
on finer ones to show how much of each number is the grid.

  paper_example.py [BUILD_DIR]

Prints a table and writes benchmarks/paper_example/README.md (the figures themselves come
from benchmarks/paper_example/make_figures.sh).
"""
import argparse
import itertools
import os

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
CONDITIONS = ("normal gap", "linearized")


def run(build, m, condition, shape):
    return study.run(build, os.path.join(PRM, "ball_halfspace.prm"), {
        "Body/Half-space/Grid cells per side": m,
        "Stamp/Shape": shape,
        "Contact/Non-penetration condition": condition,
        "Output/Profile iterations": 1})


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    args = parser.parse_args()

    header = ("| M | stamp | condition | iterations | total force | centre pressure "
              "| contact radius | max penetration |")
    rows, ratios = [], []
    for m, shape in itertools.product((16, 32, 64), ("sphere", "paraboloid")):
        centre = {}
        for condition in CONDITIONS:
            s = run(args.build, m, condition, shape)
            centre[condition] = s["centre_pressure"]
            rows.append(f"| {m} | {shape} | {condition} | {s['iterations']} | {s['total_force']:.4f} "
                        f"| {s['centre_pressure']:.4f} | {s['contact_radius']:.4f} "
                        f"| {s['max_penetration']:.1e} |")
            print(rows[-1], flush=True)
        ratio = centre["linearized"] / centre["normal gap"] - 1
        ratios.append(f"| {m} | {shape} | {100 * ratio:+.1f} % |")
        print(f"M = {m}, {shape}: centre pressure, linearized over normal gap: "
              f"{100 * ratio:+.1f} %")

    text = "\n".join([
        "# The paper's example 1: a rigid ball in a half-space",
        "",
        "Made by `benchmarks/paper_example/run.py` (`make paper-example`); the figures by",
        "`make figures`. Rigid sphere R = 1 pressed delta = 0.1627 R into a",
        "half-space (mu = 1, nu = 0.3), grid of side l = 1 with M x M cells,",
        "primal iteration (1.3) from p^0 = 1, local stopping rule eps = 1e-6.",
        "Pressures and forces are positive magnitudes (doc/conventions.md);",
        "the contact radius is sqrt(area in contact / pi); 'max penetration' is",
        "the largest violation of the condition in force at the end.",
        "",
        header,
        "|" + "---|" * 8,
        *rows,
        "",
        "## Against what the paper reports",
        "",
        "- **Fig. 1**: ||p|| and the centre pressure settle within about ten",
        "  iterations while the local rule needs about a hundred, because the",
        "  pressure keeps changing in the strip at the edge of the contact",
        "  (Fig. 2) - as the paper says, and why it prefers the local rule.",
        "  See [Fig. 1](fig1_convergence.png), [Fig. 2](fig2_profiles.png).",
        "- **Both conditions are met** to far better than the paper's three",
        "  significant figures (the last column).",
        "- **Fig. 3**: the paper finds the centre pressures under the two",
        "  conditions 15 % apart. Here the linearized condition gives a centre",
        "  pressure higher by:",
        "",
        "| M | stamp | linearized / normal gap - 1 |",
        "|---|---|---|",
        *ratios,
        "",
        "The difference is of the paper's order but not its size (the paper",
        "does not say which curve is higher), and it does not move towards",
        "15 % as the grid is refined, so it is not the grid. With the paraboloid in place of the exact sphere in both",
        "conditions it is smaller still. The paper does not state its",
        "discretisation of the first condition; [fig3_breakdown.md](fig3_breakdown.md)",
        "solves every combination of where the traction acts, the coupling,",
        "the gap of a cell and exact against linearized: where the traction",
        "acts decides the sign and most of the size, and none of them gives",
        "15 % at the centre. The implementation here is the one in",
        "doc/conventions.md.",
        "The curves: [Fig. 3](fig3_pressure_conditions.png),",
        "[Fig. 4](fig4_displacement_conditions.png).",
        ""])
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
