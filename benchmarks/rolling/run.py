#!/usr/bin/python3
"""Steady rolling on the half-space, measured (doc/rolling.md draws on it).

  rolling_study.py [BUILD_DIR] [--max-m 256]

1. Iterations and time for the paper's rolling scene (prm/rolling_paper.prm)
   as M grows, for each method and scheme that can solve it.
   The rolling block (prm/rolling_block.prm) on two finite-element meshes,
   first order (the paper's scheme) and Anderson.
2. The iterations at M = 16 for several eps, beside the paper's N ~ 150-200.
3. The paper's scene under each reading of the ball's velocity, and free.
4. The creep curve F_x/(f P) against the creepage, beside Kalker's linear
   theory and the full-slip limit (nu = 0.5, where Kalker's C11 is exact).
5. Figures of the paper's scene: the stick/slip map, the traction along the
   rolling diameter, and the analogue of the paper's Fig. 5; and of
   Carter's cylinder on a block (--part carter: that figure alone).

Prints the tables as it goes, writes benchmarks/rolling/README.md and the PNGs
beside this script.
"""
import argparse
import csv
import math
import os
import platform
import dualcontact

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
FIGURES = HERE


def run(build, scene, settings, vtu=False):
    """Run a scene with --set overrides; return (summary, output directory)."""
    os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
    result = dualcontact.run(scene, dict({"Output/Write VTU": vtu, "Output/Profile iterations": 1}, **settings),
                             check=False)
    summary = result.summary
    summary["exit"] = result.status
    return summary, result.directory


def read_csv(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


PAPER = os.path.join(TOP, "prm", "rolling_paper.prm")
METHODS = [("direct", "first order"), ("direct", "anderson"), ("march", "accelerated"),
           ("march", "anderson")]


def speed_table(build, max_m, lines):
    lines += ["## Iterations and time, the paper's scene (kinematic, ball surface)", "",
              "Local rule, eps = 1e-7 (absolute, as in prm/rolling_paper.prm). "
              "Iterations count every inner iteration, the normal load's included; "
              "each applies [B] once.", "",
              "| M | method | scheme | iterations | rolling steps | wall s | F_x/(f P) "
              "| stick / contact area | exit |", "|" + "---|" * 9]
    m = 16
    while m <= max_m:
        for method, scheme in METHODS:
            if method == "march" and m > 64:
                continue  # one static solve per cell: the table shows its growth by 64
            s, _ = run(build, PAPER, {"Body/Half-space/Grid cells per side": m,
                                      "Loading/Rolling/Method": method,
                                      "Solver/Scheme": scheme,
                                      "Solver/Maximum iterations": 100000})
            stick = s["stick_area"] / max(s["contact_area"], 1e-30)
            lines.append(f"| {m} | {method} | {scheme} | {s['iterations']} "
                         f"| {s['rolling_steps']} | {s['wall_seconds']:.2f} "
                         f"| {s['creep_force_ratio_x']:.4f} | {stick:.3f} | {s['exit']} |")
            print(lines[-1], flush=True)
        m *= 2
    lines.append("")


BLOCK = os.path.join(TOP, "prm", "rolling_block.prm")


def fem_table(build, lines):
    """The rolling scene on finite-element meshes: prm/rolling_block.prm with
    the contact zone refined once less and as the scene (h = 0.0625, 0.03125)."""
    lines += ["## Iterations and time on finite-element meshes", "",
              "prm/rolling_block.prm (ball R = 1 pressed 0.05 into a 4 x 4 x 2 block, Q1, "
              "nu = 0.3, f = 0.2, creepage 0.0005), direct method, eps = 1e-7; the local "
              "refinements set the node step h on the contact zone. Each iteration is one "
              "elastic solve of the same matrix and AMG; the elastic solves count besides "
              "them the step's power iteration (about 30).", "",
              "| local refinements | h | dofs | contact nodes | scheme | iterations "
              "| elastic solves | wall s | F_x/(f P) | stick radius | exit |",
              "|" + "---|" * 11]
    for refinements, h in ((2, 0.0625), (3, 0.03125)):
        for scheme in ("first order", "anderson"):
            # A row takes up to minutes: say what is running.
            print(f"rolling block, {refinements} local refinements, {scheme} ...", flush=True)
            s, _ = run(build, BLOCK, {"Body/Finite element/Local refinements": refinements,
                                      "Solver/Scheme": scheme,
                                      "Solver/Maximum iterations": 20000})
            lines.append(f"| {refinements} | {h} | {s['dofs']} | {s['contact_nodes']} "
                         f"| {scheme} | {s['iterations']} | {s['elastic_solves']} "
                         f"| {s['wall_seconds']:.1f} | {s['creep_force_ratio_x']:.4f} "
                         f"| {s['stick_radius']:.4f} | {s['exit']} |")
            print(lines[-1], flush=True)
    lines.append("")


def tolerance_table(build, lines):
    """The paper's N ~ 150-200 at M = 16 against ours, eps being unknown there."""
    lines += ["## Against the paper's N ~ 150-200 (M = 16, direct)", "",
              "| eps | scheme | iterations | F_x/(f P) |", "|" + "---|" * 4]
    for eps in ("1e-3", "1e-4", "1e-5", "1e-7"):
        for scheme in ("first order", "anderson"):
            s, _ = run(build, PAPER, {"Solver/Tolerance": eps, "Solver/Scheme": scheme})
            lines.append(f"| {eps} | {scheme} | {s['iterations']} "
                         f"| {s['creep_force_ratio_x']:.4f} |")
            print(lines[-1], flush=True)
    lines.append("")


def readings_table(build, lines):
    lines += ["## The paper's scene under each reading", "",
              "M = 16 (the paper's grid) and M = 64; Anderson, direct.", "",
              "| M | reading | creepage | F_x/(f P) | F_z | stick area | slip area | iterations |",
              "|" + "---|" * 8]
    readings = [("kinematic, ball surface", {"Loading/Rolling/Mode": "kinematic",
                                             "Loading/Rolling/Ball velocity at": "ball surface"}),
                ("kinematic, contact plane", {"Loading/Rolling/Mode": "kinematic",
                                              "Loading/Rolling/Ball velocity at": "contact plane"}),
                ("free (F_x = 0)", {"Loading/Rolling/Mode": "free"})]
    for m in (16, 64):
        for name, settings in readings:
            s, _ = run(build, PAPER, dict(settings, **{"Body/Half-space/Grid cells per side": m}))
            lines.append(f"| {m} | {name} | {s['longitudinal_creepage']:.5f} "
                         f"| {s['creep_force_ratio_x']:+.4f} | {s['total_force']:.5f} "
                         f"| {s['stick_area']:.4f} | {s['slip_area']:.4f} | {s['iterations']} |")
            print(lines[-1], flush=True)
    lines.append("")


def creep_curve(build, lines):
    """nu = 0.5 paraboloid, a = 0.1, f = 0.3: F_x/(f P) against xi R / (f a)."""
    scene = os.path.join(TOP, "tests", "cli", "rolling_kalker_linear_32.prm")
    lines += ["## Creep curve (nu = 0.5, a = 0.1 R, f = 0.3, M = 32 over 3.2 a)", "",
              "| xi R/(f a) | F_x/(f P) | Kalker linear | stick / contact area |",
              "|" + "---|" * 4]
    points = []
    for x in (0.02, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0):
        xi = x * 0.3 * 0.1
        s, _ = run(build, scene, {"Loading/Rolling/Longitudinal creepage": xi})
        f_p = 0.3 * s["total_force"]
        linear = s["kalker_linear_force_x"] / f_p
        points.append((x, s["creep_force_ratio_x"], linear))
        stick = s["stick_area"] / max(s["contact_area"], 1e-30)
        lines.append(f"| {x} | {s['creep_force_ratio_x']:+.4f} | {linear:+.4f} | {stick:.3f} |")
        print(lines[-1], flush=True)
    lines.append("")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([p[0] for p in points], [-p[1] for p in points], "o-", label="dualcontact")
    ax.plot([0, 0.35], [0, -points[0][2] / points[0][0] * 0.35], "--",
            label="Kalker linear, C11 = 5.20")
    ax.axhline(1, color="gray", lw=0.8, label="full slip, |F_x| = f P")
    ax.set_xlabel("creepage  xi R / (f a)")
    ax.set_ylabel("-F_x / (f P)")
    ax.set_title("Creep curve, rigid ball on a half-space, nu = 0.5")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(FIGURES, "rolling_creep_curve.png"), dpi=120)


def carter_figure(build):
    """Carter's cylinder on the block (prm/carter_strip.prm) and once more
    refined: the force carried from the leading edge and the nodal traction
    against Carter's; doc/rolling.md quotes the printed errors."""
    from dualcontact.carter import carter_distribution_errors, carter_traction
    scene = os.path.join(TOP, "prm", "carter_strip.prm")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True)
    for label, settings in (("scene, h = 0.0156", {}),
                            ("refined, h = 0.0078", {"Body/Finite element/Local refinements": 5,
                                                     "Body/Finite element/Refinement radius": 0.3})):
        s, out = run(build, scene, settings)
        with open(os.path.join(out, "surface_points.csv")) as f:
            points = list(csv.DictReader(f))
        worst_q, worst_p = carter_distribution_errors(s, points)
        print(f"Carter, {label}: {s['contact_nodes']} contact nodes, {s['iterations']} "
              f"iterations; force from the leading edge within {100 * worst_q:.2f} % of Q of "
              f"Carter's, normal within {100 * worst_p:.2f} % of P of Hertz's; stick half-width "
              f"{s['stick_radius']:.4f} (Carter {s['cattaneo_mindlin_stick_radius']:.4f}); "
              f"Carter's creepage {s['carter_creepage']:.5f}", flush=True)
        rows = sorted((r for r in (dict((k, float(v)) for k, v in p.items()) for p in points)
                       if r["pressure"] > 0), key=lambda r: r["x"])
        a, Q = s["contact_radius"], abs(s["tangential_force_x"])
        f, P = s["friction_coefficient"], s["total_force"]
        carried, total = [], 0.
        for r in rows:
            total += r["area"] * r["traction_t1"]
            carried.append(total / Q)
        top.step([r["x"] / a for r in rows], carried, where="post", label=label)
        bottom.plot([r["x"] / a for r in rows],
                    [r["traction_t1"] / (f * 2 * P / (math.pi * a)) for r in rows], ".-",
                    label=label)
    xs = [-1 + 2 * i / 400 for i in range(401)]
    traction, cumulative = carter_traction(s)
    top.plot(xs, [cumulative(x * a) / Q for x in xs], "k--", label="Carter")
    bottom.plot(xs, [traction(x * a) / (f * 2 * P / (math.pi * a)) for x in xs], "k--",
                label="Carter")
    top.set_ylabel("force from the leading edge / Q")
    bottom.set_ylabel("nodal traction q1 / (f p0)")
    bottom.set_xlabel("x1 / a (material enters at -1)")
    top.set_title("Carter's rolling cylinder on a Q2 block, nu = 0.49")
    top.legend(fontsize=8)
    bottom.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(FIGURES, "rolling_carter.png"), dpi=110)


def paper_figures(build, lines):
    s, out = run(build, PAPER, {"Body/Half-space/Grid cells per side": 64})
    pts = read_csv(os.path.join(out, "surface_points.csv"))
    fig, ax = plt.subplots(figsize=(5, 5))
    for status, colour, name in ((1, "tab:blue", "stick"), (2, "tab:red", "slip")):
        sel = [p for p in pts if p["status"] == status]
        ax.scatter([p["x"] for p in sel], [p["y"] for p in sel], s=6, c=colour, label=name)
    ax.set_aspect("equal")
    ax.set_xlabel("x1 (the body moves along +x1 under the ball)")
    ax.set_ylabel("x2")
    ax.set_title("Stick and slip, the paper's scene at M = 64")
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(FIGURES, "rolling_stick_slip_map.png"), dpi=120)

    along = read_csv(os.path.join(out, "profile_final.csv"))
    across = read_csv(os.path.join(out, "profile_across.csv"))
    f = s["friction_coefficient"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([r["x"] for r in along], [r["traction_t1"] for r in along], label="traction t1")
    ax.plot([r["x"] for r in along], [f * r["pressure"] for r in along], "k--", lw=0.8,
            label="f |p|")
    ax.plot([r["x"] for r in along], [-f * r["pressure"] for r in along], "k--", lw=0.8)
    ax.set_xlabel("x1")
    ax.set_ylabel("traction")
    ax.set_title("Tangential traction along the rolling diameter x2 = 0")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(FIGURES, "rolling_traction_profile.png"), dpi=120)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot([r["x"] for r in along], [r["u_x"] for r in along], label="u_x")
    a1.plot([r["x"] for r in along], [r["u_z"] for r in along], label="u_z")
    a1.set_xlabel("x1")
    a1.set_title("Displacement along the motion direction")
    a1.legend()
    a2.plot([r["y"] for r in across], [r["slip_t1"] for r in across], label="slip t1")
    a2.plot([r["y"] for r in across], [r["slip_t2"] for r in across], label="slip t2")
    a2.set_xlabel("x2")
    a2.set_title("Relative velocity v_T'/|v_c| on the line x1 = 0")
    a2.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(FIGURES, "rolling_fig5.png"), dpi=120)
    lines += ["Figures: `rolling_stick_slip_map.png`, "
              "`rolling_traction_profile.png`, `rolling_fig5.png` (M = 64), "
              "`rolling_creep_curve.png`.", ""]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--max-m", type=int, default=256)
    parser.add_argument("--part", choices=("all", "carter"), default="all",
                        help="carter: Carter's figure alone (benchmarks/rolling/README.md untouched)")
    args = parser.parse_args()
    os.makedirs(FIGURES, exist_ok=True)
    carter_figure(args.build)
    if args.part == "carter":
        return
    lines = ["# Rolling benchmark", "",
             f"Made by `benchmarks/rolling/run.py` on {platform.node()} "
             f"({os.cpu_count()} cores); one process per row.", ""]
    speed_table(args.build, args.max_m, lines)
    fem_table(args.build, lines)
    tolerance_table(args.build, lines)
    readings_table(args.build, lines)
    creep_curve(args.build, lines)
    paper_figures(args.build, lines)
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/rolling/README.md")


if __name__ == "__main__":
    main()
