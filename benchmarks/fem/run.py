#!/usr/bin/python3
"""Speed/accuracy of the FEM dual algorithm: a rigid paraboloid (R = 1)
pressed delta = 0.05 into a block (quarter model, width 4, height 2, fixed
base; mu = 1, nu = 0.3), swept over global refinement x degree x contact
tolerance, plus a block-size series at a fixed surface resolution.

  benchmark_fem.py [BUILD_DIR] [--quick]

For each run: dofs, contact nodes, Uzawa iterations, elastic solves, wall
time, peak memory, the ratio (whole contact solve) / (one cold elastic solve
on the same mesh), and the total-force error against Hertz and against the
finest run. Writes benchmarks/fem/README.md and benchmarks/fem/benchmark_fem.png.
"""
import argparse
import json
import os

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")


def run(build, settings):
    return study.run(build, os.path.join(PRM, "ball_block.prm"), {
        "Stamp/Shape": "paraboloid", "Output/Profile iterations": 1,
        "Solver/Scheme": "first order", **settings})


def cold_solve_ratio(s):
    """The whole contact solve (with its matrix and AMG) over one whole cold
    elastic solve: the same matrix and AMG, then the first solve, from zero."""
    return s["contact_solve_seconds"] / max(s["assembly_seconds"] + s["first_solve_seconds"], 1e-12)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--quick", action="store_true", help="the two smallest meshes only")
    parser.add_argument("--cache", help="JSON file of finished runs, read and extended")
    args = parser.parse_args()
    fe = "Body/Finite element/"

    configurations = []
    refinements = [2, 3] if args.quick else [2, 3, 4, 5]
    for degree in (1, 2):
        for g in refinements:
            if degree == 2 and g > 4:
                continue
            for eps in ("1e-4", "1e-6"):
                # Q2 on global 4 (159k dofs) takes 8 minutes at eps 1e-4 here;
                # its eps 1e-6 run (about twice that) is left out.
                if degree == 2 and g == 4 and eps == "1e-6":
                    continue
                configurations.append(({fe + "Global refinements": g, fe + "Degree": degree,
                                        "Solver/Tolerance": eps},
                                       f"Q{degree}, global {g}, eps {eps}"))
    # The largest mesh: one more local level around the contact.
    if not args.quick:
        configurations.append(({fe + "Global refinements": 5, fe + "Local refinements": 3,
                                "Solver/Tolerance": "1e-6"},
                               "Q1, global 5 + 3 local, eps 1e-6"))
    # The accelerated scheme (Section 3) on the Q1 meshes at eps 1e-6.
    for g in refinements:
        configurations.append(({fe + "Global refinements": g, "Solver/Tolerance": "1e-6",
                                "Solver/Scheme": "accelerated"},
                               f"Q1, global {g}, eps 1e-6, accelerated"))
    if not args.quick:
        configurations.append(({fe + "Global refinements": 5, fe + "Local refinements": 3,
                                "Solver/Tolerance": "1e-6", "Solver/Scheme": "accelerated"},
                               "Q1, global 5 + 3 local, eps 1e-6, accelerated"))
    # Block size at a fixed surface resolution (h = 1/8, 1/32 near the stamp).
    sizes = [] if args.quick else [(2, 3), (4, 4), (8, 5)]
    for width, g in sizes:
        configurations.append(({fe + "Block/Width": width, fe + "Block/Height": width / 2,
                                fe + "Global refinements": g, "Solver/Tolerance": "1e-6"},
                               f"block {width} x {width} x {width / 2:g}, Q1, global {g}"))

    # --cache keeps each run's summary under its label, so an interrupted
    # sweep resumes where it stopped.
    cache = {}
    if args.cache and os.path.exists(args.cache):
        with open(args.cache) as f:
            cache = json.load(f)
    results = []
    for settings, label in configurations:
        s = cache.get(label) or run(args.build, settings)
        cache[label] = s
        if args.cache:
            with open(args.cache, "w") as f:
                json.dump(cache, f, indent=1)
        results.append((label, settings, s))
        print(f"{label:38s} dofs {s['dofs']:7d}  its {s['iterations']:4d}  "
              f"{s['wall_seconds']:7.1f} s  force {s['total_force']:.6f}  "
              f"err {s['error_total_force']:+.3e}", flush=True)

    sweep = [r for r in results if "block" not in r[0] and "accelerated" not in r[0]]
    finest = max(sweep, key=lambda r: (r[2]["dofs"], -float(r[1]["Solver/Tolerance"])))
    f_ref = finest[2]["total_force"]

    rows = []
    for label, _, s in results:
        ratio = cold_solve_ratio(s)
        rows.append(f"| {label} | {s['dofs']} | {s['contact_nodes']} | {s['iterations']} "
                    f"| {s['elastic_solves']} | {s['wall_seconds']:.1f} | {s['peak_memory_mb']:.0f} "
                    f"| {ratio:.0f} | {s['linear_iterations'] / max(s['first_solve_iterations'], 1):.0f} "
                    f"| {s['total_force']:.6f} | {s['error_total_force']:+.2e} "
                    f"| {s['total_force'] / f_ref - 1:+.2e} |")

    # Where the time goes, from the finest run.
    fs = finest[2]
    breakdown = (f"In the finest run ({finest[0]}, {fs['dofs']} dofs) the elastic solves "
                 f"took {fs['solve_seconds']:.1f} s of {fs['wall_seconds']:.1f} s "
                 f"({100 * fs['solve_seconds'] / fs['wall_seconds']:.0f} %), assembling the "
                 f"matrices and the AMG {fs['assembly_seconds']:.1f} s, mesh and dof setup "
                 f"{fs['setup_seconds']:.1f} s; {fs['linear_iterations']} CG iterations in "
                 f"{fs['elastic_solves']} solves.")

    blocks = [r for r in results if r[0].startswith("block")]
    findings = []
    if blocks:
        findings.append(
            "Block size at a fixed surface resolution: the force exceeds Hertz's "
            "half-space value by " + ", ".join(
                f"{r[2]['error_total_force']:+.1%} (width {r[1][fe + 'Block/Width']:g})"
                for r in blocks) +
            ": the excess roughly halves as the block doubles, so at width 4 the "
            "finite block, not the mesh, dominates the difference from Hertz.")
    q1 = sorted((r for r in sweep if r[1].get(fe + "Degree") == 1
                 and r[1]["Solver/Tolerance"] == "1e-6"), key=lambda r: r[2]["dofs"])
    if len(q1) > 1:
        findings.append(
            "Uzawa iterations at eps 1e-6 grow with the mesh, " +
            " -> ".join(str(r[2]["iterations"]) for r in q1) + " for " +
            " -> ".join(str(r[2]["dofs"]) for r in q1) + " dofs (Q1): the stable dual "
            "step shrinks like h (doc/theory.md section 5), and so the ratio to one cold solve "
            "grows, " + " -> ".join(
                f"{cold_solve_ratio(r[2]):.0f}" for r in q1) +
            ".")
    all_runs = {r[0]: r[2] for r in results}
    pairs = [(l.replace(", accelerated", ""), l) for l in all_runs
             if l.endswith("accelerated") and l.replace(", accelerated", "") in all_runs]
    if pairs:
        findings.append(
            "The accelerated scheme (Solver/Scheme, restarted Nesterov momentum) on the "
            "same Q1 meshes at eps 1e-6: iterations " + ", ".join(
                f"{all_runs[f]['iterations']} -> {all_runs[a]['iterations']}" for f, a in pairs) +
            " (elastic solves " + ", ".join(
                f"{all_runs[a]['elastic_solves'] / all_runs[f]['elastic_solves']:.2f}" for f, a in pairs) +
            " of the first-order run's; the solves are "
            f"{100 * fs['solve_seconds'] / fs['wall_seconds']:.0f} % of the finest run's time), the force the "
            "same to " + f"{max(abs(all_runs[a]['total_force'] / all_runs[f]['total_force'] - 1) for f, a in pairs):.1e}" +
            ". Solve counts, not wall times, are compared: with `--cache` the two rows "
            "of a pair may come from different sweeps.")
    by_label = {r[0]: r[2] for r in sweep}
    eps_effect = [abs(by_label[l]["total_force"] / by_label[l.replace("1e-4", "1e-6")]["total_force"] - 1)
                  for l in by_label if l.endswith("1e-4") and l.replace("1e-4", "1e-6") in by_label]
    its_ratio = [by_label[l]["iterations"] / by_label[l.replace("1e-4", "1e-6")]["iterations"]
                 for l in by_label if l.endswith("1e-4") and l.replace("1e-4", "1e-6") in by_label]
    if eps_effect:
        findings.append(f"Stopping at eps 1e-4 instead of 1e-6 changes the force by up to "
                        f"{max(eps_effect):.2%} on the same mesh, with "
                        f"{min(its_ratio):.0%} to {max(its_ratio):.0%} of the iterations.")

    text = "\n".join([
        "# FEM dual algorithm: speed and accuracy",
        "",
        "Made by `benchmarks/fem/run.py` (`make benchmark-fem`), one process per row, "
        "one MPI rank. Scene: `prm/ball_block.prm` with a paraboloid stamp (R = 1, "
        "delta = 0.05, Hertz a = 0.224, P = 0.0426), quarter model of a block 4 x 4 x 2 "
        "fixed at its base, 2 local refinements within r = 0.4. 'ratio' is the whole "
        "contact solve (its matrix and AMG, the step estimate and the iterations) over "
        "one whole cold elastic solve on the same mesh (the same matrix and AMG, then the "
        "run's first solve, from zero); 'CG ratio' the CG iterations of all its elastic "
        "solves over those of that first one, which machine noise cannot move. 'err Hertz' is the total force against Hertz's half-space "
        "value; 'err finest' against the finest run of the sweep "
        f"({finest[0]}).",
        "",
        "| run | dofs | contact nodes | iterations | solves | wall s | peak MB | ratio "
        "| CG ratio | total force | err Hertz | err finest |",
        "|" + "---|" * 12,
        *rows,
        "",
        breakdown,
        "",
        *[f + "\n" for f in findings],
        "The raw summaries of these runs are in `runs.json` (written with "
        "`--cache benchmarks/fem/runs.json`, which also lets an interrupted sweep "
        "resume or a new row be added without re-running the others). The plot "
        "`benchmark_fem.png` shows the force error against the finest run "
        "over wall time.",
        "",
        "![error against time](benchmark_fem.png)",
        ""])
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write(text)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for degree in (1, 2):
            for eps, marker in (("1e-4", "o"), ("1e-6", "s")):
                pts = [(r[2]["wall_seconds"], abs(r[2]["total_force"] / f_ref - 1))
                       for r in sweep if r[1].get(fe + "Degree", 1) == degree
                       and r[1]["Solver/Tolerance"] == eps and r is not finest]
                if pts:
                    ax.loglog(*zip(*pts), marker=marker, label=f"Q{degree}, eps {eps}")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("|force / finest - 1|")
        ax.legend()
        ax.set_title("FEM dual: error against time")
        fig.tight_layout()
        os.makedirs(HERE, exist_ok=True)
        fig.savefig(os.path.join(HERE, "benchmark_fem.png"), dpi=120)
    except ImportError:
        pass
    print("written to benchmarks/fem/README.md")


if __name__ == "__main__":
    main()
