#!/usr/bin/python3
"""Time and memory against unknowns, both engines, with fitted exponents (benchmarks/scaling/README.md).

  scaling_study.py [BUILD_DIR]
  scaling_study.py [BUILD_DIR] --part fem-cost [--levels 2 3 4 5] [--two-ranks 6]
  scaling_study.py [BUILD_DIR] --part counts [--levels 2 3 4 5] [--two-ranks 6] [--levels-2d 3 4 5 6 7 8]

The half-space: the paper's ball (prm/ball_halfspace.prm) on M = 32 ... 1024,
conjugate gradients, relative tolerance 1e-8; then M = 32 ... 2048 with
preconditioned conjugate gradients (measured FFT plans, 2 threads). The FEM: the ball on a block
(prm/ball_block.prm, Q1, dual, conjugate gradients, relative tolerance 1e-6)
at 2 ... 5 global refinements, plain and preconditioned. One rank. Each row: unknowns, iterations,
operator applications, the contact solve's and the whole run's wall time,
the peak resident memory; then the least-squares exponent p of
time ~ n^p and memory ~ n^p over the rows (memory above the process's own
floor, the smallest run's). Last, the FEM contact solve's cost in cold
elastic solves (the preconditioned dual, and the active-set step): its CG
iterations over those of a cold solve, and its time over that solve's (the
solves alone, and the whole, matrix and AMG on both sides); --part fem-cost
makes that table alone (to benchmarks/scaling/fem_cost.md), with the levels
--two-ranks on two ranks after it (6 refinements: 1.2 million dofs).
--part counts tabulates the FEM dual's iteration counts level by level at
five depths (to benchmarks/scaling/counts.md), with the mean count's growth per
refinement; --levels-2d adds the cylinder on a block in plane strain
(prm/cylinder_plane_strain.prm, Q1, dual).
"""
import argparse
import math
import os
import platform

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")


def fit(xs, ys):
    """The slope of log y against log x (least squares)."""
    lx, ly = [math.log(x) for x in xs], [math.log(max(y, 1e-12)) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def sweep(build, scene, key, levels, settings, unknowns, lines, title):
    lines += [f"## {title}", "",
              "| unknowns | iterations | operator applications | contact solve s | run s | peak MB |",
              "|---|---|---|---|---|---|"]
    rows = []
    for level in levels:
        s = study.run(build, os.path.join(PRM, scene), dict(settings, **{key: level}))
        rows.append((s[unknowns], s["iterations"], s["operator_applications"],
                     s["contact_solve_seconds"], s["wall_seconds"], s["peak_memory_mb"]))
        lines.append("| " + " | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in rows[-1]) + " |")
        print(lines[-1], flush=True)
    n = [r[0] for r in rows]
    floor = min(r[5] for r in rows)
    fine = [r for r in rows if r[5] - floor > 0.1 * floor] or rows[-2:]
    lines += ["", f"Fitted exponents over the rows: contact solve time ~ n^{fit(n, [r[3] for r in rows]):.2f}, "
              f"iterations ~ n^{fit(n, [r[1] for r in rows]):.2f}, "
              f"memory above the smallest run's {floor:.0f} MB ~ n^"
              f"{fit([r[0] for r in fine], [r[5] - floor + 1e-9 for r in fine]):.2f} "
              f"(over the {len(fine)} rows where it is more than a tenth of that).", ""]
    return rows


def fem_sweep(build, scheme, lines, what):
    """The ball on a block, Q1 dual to 1e-6 relative, by @p scheme on global refinements 2-5."""
    sweep(build, "ball_block.prm", "Body/Finite element/Global refinements", (2, 3, 4, 5),
          {"Solver/Scheme": scheme, "Solver/Tolerance": 1e-6, "Solver/Tolerance meaning": "relative"},
          "dofs", lines, f"FEM ball on a block, Q1 dual, {what}")


def fem_cost(build, levels, ranks, lines):
    """The FEM dual's contact solve in cold solves, level by level: the
    preconditioned conjugate gradients, then the active-set step.

    A cold solve is what one elastic solve of the body costs from nothing:
    its matrix and AMG, then CG from zero to the linear tolerance. The
    conjugate-gradient run measures it (its first solve is a full one from
    zero, on the dual's system of the same mesh); both schemes are set
    against it, in CG iterations and in wall time two ways: the solves
    alone, and the whole contact solve (which builds its own matrix and AMG)
    against the whole cold solve."""
    lines += [f"## FEM contact solve in cold elastic solves ({ranks} rank(s))", "",
              "| dofs | contact nodes | scheme | iterations | elastic solves | CG iterations | "
              "CG in the cold solve | CG ratio | contact solve s | of it matrices and AMG s | "
              "cold solve's CG s | time ratio, solves | time ratio, whole | peak MB |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for level in levels:
        cold = None
        for scheme in ("preconditioned conjugate gradient", "active set"):
            s = study.run(build, os.path.join(PRM, "ball_block.prm"),
                                     {"Body/Finite element/Global refinements": level,
                                      "Solver/Scheme": scheme,
                                      "Solver/Tolerance": 1e-6, "Solver/Tolerance meaning": "relative"},
                                     ranks=ranks)
            if cold is None:
                cold = {"cg": s["first_solve_iterations"], "cg_s": s["first_solve_seconds"]}
            # A cold solve builds the same matrix and AMG as the scheme's
            # run (the contact lines change a few rows only): taken from
            # that run, so that two runs' noise stays out of the ratio.
            solves_s = s["contact_solve_seconds"] - s["assembly_seconds"]
            whole_cold_s = s["assembly_seconds"] + cold["cg_s"]
            lines.append(f"| {s['dofs']} | {s['contact_nodes']} | {scheme} | {s['iterations']} | "
                         f"{s['elastic_solves']} | {s['linear_iterations']} | {cold['cg']} | "
                         f"{s['linear_iterations'] / cold['cg']:.1f} | {s['contact_solve_seconds']:.3g} | "
                         f"{s['assembly_seconds']:.3g} | {cold['cg_s']:.3g} | "
                         f"{solves_s / cold['cg_s']:.1f} | {s['contact_solve_seconds'] / whole_cold_s:.2f} | "
                         f"{s['peak_memory_mb']:.0f} |")
            print(lines[-1], flush=True)
    lines += ["", "The ball on a block (prm/ball_block.prm), Q1, the dual to 1e-6 relative, by "
              "conjugate gradients preconditioned with the half-space's compliance on S_c "
              "(doc/theory.md section 7) and by the active-set step (section 9). The cold solve "
              "is one elastic solve of the body from nothing: its matrix and AMG, then CG from "
              "zero, which the conjugate-gradient run's first solve is (a full one; the "
              "active-set step's first is a loose one). 'CG ratio': the CG iterations of all the "
              "contact solve's elastic solves over those of the cold solve. 'time ratio, solves': "
              "the contact solve less its matrices and AMG, over the cold solve's CG. 'time ratio, "
              "whole': the whole contact solve, which builds its own matrix and AMG, over the whole "
              "cold solve, the same matrices and AMG (the row's own, so that one run's build time "
              "stands on both sides) and the cold CG. Single runs on a shared machine, whose "
              "times vary by up to 30 %. Each solve starts from the projection of its answer onto the last twelve "
              "solutions and stops at the linear tolerance (1e-10) times the load's scale "
              "(section 8). Issue 8's target is a ratio of 3.", ""]


# The counts study's scenes: the ball on a block, and the cylinder on a block
# in plane strain, from the nested start (its default) and from Hertz's set,
# which is too wide there: the footer. Each variant is a label and its settings.
ACTIVE_SET = {"Solver/Scheme": "active set"}
COUNT_SCENES = {
    "ball_block": dict(prm="ball_block.prm", depths=(0.04, 0.045, 0.05, 0.055, 0.06), settings={},
                       variants=(("active set", ACTIVE_SET),
                                 ("preconditioned conjugate gradient",
                                  {"Solver/Scheme": "preconditioned conjugate gradient"}))),
    "cylinder_plane_strain": dict(prm="cylinder_plane_strain.prm", depths=(0.008, 0.009, 0.01, 0.011, 0.012),
                                  settings={"Body/Finite element/Degree": 1, "Contact/Algorithm": "dual"},
                                  # section 7's preconditioner is 3D only
                                  variants=(("active set, nested start", ACTIVE_SET),
                                            ("active set, Hertz's set", dict(ACTIVE_SET,
                                                                             **{"Solver/Nested start": "off"})))),
}


def count_rows(build, scene, levels, two_rank_levels, lines, means):
    """One scene's rows of the counts table: each level at several depths,
    since one depth's count moves by a step with where the rim falls between
    the nodes, and a trend shows only in the mean over depths."""
    spec = COUNT_SCENES[scene]
    for label, variant in spec["variants"]:
        for level, ranks in [(lv, 1) for lv in levels] + [(lv, 2) for lv in two_rank_levels]:
            if ranks > 1 and variant != ACTIVE_SET:
                continue
            runs = [study.run(build, os.path.join(PRM, spec["prm"]),
                                         dict(spec["settings"], **variant,
                                              **{"Body/Finite element/Global refinements": level,
                                                 "Loading/Depth": depth,
                                                 "Solver/Tolerance": 1e-6,
                                                 "Solver/Tolerance meaning": "relative"}),
                                         ranks=ranks) for depth in spec["depths"]]
            counts = [r["iterations"] for r in runs]
            means.setdefault((scene, label), []).append((level, sum(counts) / len(counts)))
            lines.append(f"| {label} | {level} | {ranks} | {runs[0]['dofs']} | {runs[0]['contact_nodes']} | "
                         + " | ".join(map(str, counts)) + f" | {sum(counts) / len(counts):.1f} | {max(counts)} | "
                         f"{sum(r['linear_iterations'] for r in runs) / len(runs):.1f} | "
                         f"{sum(r['contact_solve_seconds'] for r in runs) / len(runs):.2f} |")
            print(lines[-1], flush=True)


def count_table_head(scene, lines):
    depths = COUNT_SCENES[scene]["depths"]
    lines += [f"## {COUNT_SCENES[scene]['prm']}", "",
              f"| scheme | global refinements | ranks | dofs | contact nodes at depth {depths[0]} | "
              + " | ".join(f"depth {d}" for d in depths) + " | mean | max | mean CG iterations | "
              "mean contact solve s |",
              "|---|---|---|---|---|" + "---|" * len(depths) + "---|---|---|---|"]


def fem_counts(build, levels, two_rank_levels, levels_2d, lines):
    """The FEM dual's iteration counts against the mesh: the ball on a block
    at @p levels (and @p two_rank_levels on two ranks), the plane-strain
    cylinder at @p levels_2d."""
    means = {}
    count_table_head("ball_block", lines)
    count_rows(build, "ball_block", levels, two_rank_levels, lines, means)
    lines += [""]
    if levels_2d:
        count_table_head("cylinder_plane_strain", lines)
        count_rows(build, "cylinder_plane_strain", levels_2d, [], lines, means)
        lines += [""]
    for (scene, label), rows in means.items():
        xs, ys = [r[0] for r in rows], [r[1] for r in rows]
        if len(xs) < 2:
            continue  # no trend from one level
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        lines.append(f"- {COUNT_SCENES[scene]['prm']}, {label}: the mean count grows by {slope:.2f} "
                     f"iterations per refinement (least squares over global refinements {xs[0]}-{xs[-1]}).")
    lines += ["", "The dual to 1e-6 relative, at each depth. prm/ball_block.prm: Q1; a refinement halves "
              "h and multiplies the dofs by about 7. The active-set step starts from Hertz's set and ends "
              "when the set repeats (doc/theory.md section 9); the preconditioned conjugate gradients are "
              "section 7's. Why the active-set step's mean still rises (Hertz's set falls short of the "
              "rim by a fixed length, and a rim point's release frees its neighbours only at the next "
              "step) and what was tried against it: section 9. prm/cylinder_plane_strain.prm: Q1 and the "
              "dual (the scene itself is Q2 and primal); a refinement multiplies the dofs by about 4. "
              "In plane strain Hertz's set, the half overlap's (half-width sqrt(R delta)), is about 1.5 "
              "times too wide (a cylinder's contact width does not follow from the approach alone), and "
              "each step frees about half of the points still too many: from it the count grows by about "
              "one a refinement. The nested start (Solver/Nested start, on by default in plane strain) "
              "solves the scene on each coarser mesh first, down to the coarse one, and starts each level "
              "from the contact area of the level below; the iterations counted are the fine level's, the "
              "contact solve's time includes the coarser levels' (their meshes, matrices and solves). "
              "Section 9.", ""]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--part", choices=["all", "fem-cost", "counts"], default="all")
    parser.add_argument("--levels", type=int, nargs="+", default=[2, 3, 4, 5])
    parser.add_argument("--two-ranks", type=int, nargs="*", default=[])
    parser.add_argument("--levels-2d", type=int, nargs="*", default=[],
                        help="--part counts: the plane-strain cylinder's levels")
    args = parser.parse_args()
    build = args.build
    if args.part == "counts":
        lines = ["# The FEM dual's iteration counts against the mesh", "",
                 f"Made by `benchmarks/scaling/run.py --part counts --levels {' '.join(map(str, args.levels))}"
                 f"{' --two-ranks ' + ' '.join(map(str, args.two_ranks)) if args.two_ranks else ''}"
                 f"{' --levels-2d ' + ' '.join(map(str, args.levels_2d)) if args.levels_2d else ''}` "
                 f"on {platform.node()} ({os.cpu_count()} cores).", ""]
        fem_counts(build, args.levels, args.two_ranks, args.levels_2d, lines)
        with open(os.path.join(HERE, "counts.md"), "w") as f:
            f.write("\n".join(lines))
        print("wrote benchmarks/scaling/counts.md")
        return
    if args.part == "fem-cost":
        lines = ["# The FEM contact solve in cold elastic solves", "",
                 f"Made by `benchmarks/scaling/run.py --part fem-cost --levels "
                 f"{' '.join(map(str, args.levels))}"
                 f"{' --two-ranks ' + ' '.join(map(str, args.two_ranks)) if args.two_ranks else ''}` "
                 f"on {platform.node()} "
                 f"({os.cpu_count()} cores).", ""]
        fem_cost(build, args.levels, 1, lines)
        if args.two_ranks:
            fem_cost(build, args.two_ranks, 2, lines)
        with open(os.path.join(HERE, "fem_cost.md"), "w") as f:
            f.write("\n".join(lines))
        print("wrote benchmarks/scaling/fem_cost.md")
        return
    lines = ["# Scaling: time and memory against unknowns", "",
             f"Made by `benchmarks/scaling/run.py` on {platform.node()} ({os.cpu_count()} cores, one "
             "rank). Unknowns: grid cells (half-space) or displacement dofs (FEM).", ""]
    rows = sweep(build, "ball_halfspace.prm", "Body/Half-space/Grid cells per side", (32, 64, 128, 256, 512, 1024),
          {"Solver/Scheme": "conjugate gradient", "Solver/Tolerance": 1e-8,
           "Solver/Tolerance meaning": "relative", "Solver/Maximum iterations": 100000},
          "contact_points", lines, "Half-space, the paper's ball, conjugate gradients")
    fast = sweep(build, "ball_halfspace.prm", "Body/Half-space/Grid cells per side",
                 (32, 64, 128, 256, 512, 1024, 2048),
                 {"Solver/Scheme": "preconditioned conjugate gradient", "Solver/Tolerance": 1e-8,
                  "Solver/Tolerance meaning": "relative", "Solver/Maximum iterations": 100000,
                  "Body/Half-space/FFT planning": "measure", "Body/Half-space/FFT threads": 2},
                 "contact_points", lines,
                 "Half-space, the same ball, preconditioned conjugate gradients, FFTW measured plans, 2 threads")
    lines += ["The same stopping rule and tolerance; the preconditioner is [B]'s circulant inverse "
              "(doc/theory.md section 6). Each iteration costs up to three FFT pairs (the evaluation, the "
              "line minimum, the preconditioner) against two, the evaluation skipped where the "
              "residual follows by linearity. The plans are timed once at setup "
              "(FFT planning = measure), which the contact solve does not include and the run does.", ""]
    for name, table in (("conjugate gradients", rows), ("preconditioned conjugate gradients", fast)):
        by_m = {round(math.sqrt(r[0])): r for r in table}
        biggest = max(by_m)
        lines += [f"Against issue 8's targets, {name}: M = 256 to 1e-8 relative in "
                  f"{by_m[256][3]:.3g} s (target 0.3 s), M = 1024 in {by_m[1024][3]:.3g} s (target 5 s), "
                  f"M = {biggest} at {by_m[biggest][5]:.0f} MB peak (target: M = 2048 within 2 GB), "
                  f"at most {max(r[1] for r in table)} iterations (target 150).", ""]
    fem_sweep(build, "conjugate gradient", lines, "conjugate gradients")
    fem_sweep(build, "preconditioned conjugate gradient", lines,
              "preconditioned with the half-space compliance")
    lines += ["The preconditioner is the half-space's compliance on the S_c nodes, its self terms "
              "fitted to the body by one elastic solve (doc/theory.md section 7); an iteration costs "
              "one elastic solve once the contact set has settled, two while it changes (the "
              "residual by linearity, doc/theory.md section 6), with or without it.", ""]
    fem_sweep(build, "active set", lines, "the active-set step")
    lines += ["Each iteration of the active-set step is one elastic solve with the contact set held, "
              "on one matrix and one AMG for every set (doc/theory.md section 9); the contact solve "
              "includes building them, which at the finest row is most of it (benchmarks/scaling/fem_cost.md).", ""]
    fem_cost(build, (2, 3, 4, 5), 1, lines)
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/scaling/README.md")


if __name__ == "__main__":
    main()
