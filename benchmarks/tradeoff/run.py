#!/usr/bin/python3
"""The speed/accuracy trade, measured (benchmarks/tradeoff/README.md).

  tradeoff_study.py [BUILD_DIR] [--cache FILE] [--engine halfspace|fem|both]

For the ball in the half-space (prm/ball_halfspace.prm, the paper's depth)
and the ball on a block (prm/ball_block.prm), every combination of grid or
mesh level, element degree (FEM), stopping tolerance (relative) and scheme
is run once; each run's force error is taken against the model's own limit
(Richardson extrapolation of reference runs on the finest levels, stopped at
a relative tolerance of 1e-10), and set against its wall time. Writes
benchmarks/tradeoff/README.md with the tables, the Pareto fronts (tradeoff_*.png)
and "to get the force within 1 % / 0.1 % / 0.01 %, use ...".

Runs already in the cache (default benchmarks/tradeoff/runs.json) are not rerun, so
an interrupted study goes on where it stopped; delete the file to measure
afresh. Prints each run as it goes.
"""
import argparse
import json
import math
import os
import platform

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
TOLERANCES = (1e-2, 1e-3, 1e-4, 1e-6)
TARGETS = (1e-2, 1e-3, 1e-4)
REFERENCE_TOLERANCE = 1e-10

ENGINES = {
    "halfspace": {
        "title": "The ball in the half-space (primal)",
        "scene": "ball_halfspace.prm",
        "levels": [{"Body/Half-space/Grid cells per side": m} for m in (8, 16, 32, 64, 128, 256)],
        "reference": [{"Body/Half-space/Grid cells per side": m} for m in (128, 256, 512)],
        "schemes": ("first order", "accelerated", "anderson", "conjugate gradient"),
        "size": "contact_points",
    },
    "fem": {
        "title": "The ball on a block (FEM dual)",
        "scene": "ball_block.prm",
        "levels": [{"Body/Finite element/Degree": d, "Body/Finite element/Global refinements": g}
                   for d, gs in ((1, (1, 2, 3, 4)), (2, (1, 2, 3))) for g in gs],
        "reference": [{"Body/Finite element/Degree": 2, "Body/Finite element/Global refinements": g}
                      for g in (2, 3, 4)],
        "schemes": ("first order", "anderson", "conjugate gradient"),
        "size": "dofs",
    },
}


def label_of(level):
    if "Body/Half-space/Grid cells per side" in level:
        return f"M = {level['Body/Half-space/Grid cells per side']}"
    return (f"Q{level['Body/Finite element/Degree']}, "
            f"global {level['Body/Finite element/Global refinements']}")


def measure(cache, build, engine, level, scheme, tolerance):
    key = f"{engine} | {label_of(level)} | {scheme} | {tolerance:g}"
    if key not in cache:
        settings = dict(level, **{"Solver/Scheme": scheme, "Solver/Tolerance": tolerance,
                                  "Solver/Tolerance meaning": "relative",
                                  "Solver/Maximum iterations": 50000,
                                  "Output/Print timings": "false"})
        s = study.run(build, os.path.join(PRM, ENGINES[engine]["scene"]), settings)
        cache[key] = {k: s[k] for k in ("total_force", "iterations", "wall_seconds", "converged",
                                         "operator_applications", ENGINES[engine]["size"])}
        cache[key].update(level=label_of(level), scheme=scheme, tolerance=tolerance)
        print(f"{key}: force {s['total_force']:.8g}, {s['iterations']} iterations, "
              f"{s['wall_seconds']:.3g} s", flush=True)
    return cache[key]


def measure_engine(cache, build, engine, save):
    spec = ENGINES[engine]
    refs = [measure(cache, build, engine, level, "conjugate gradient", REFERENCE_TOLERANCE)
            for level in spec["reference"]]
    save()
    limit, order = study.richardson_limit([r["total_force"] for r in refs])
    for r in refs:
        r["error"] = abs(r["total_force"] / limit - 1)
    runs = []
    for level in spec["levels"]:
        for scheme in spec["schemes"]:
            for tolerance in TOLERANCES:
                r = dict(measure(cache, build, engine, level, scheme, tolerance))
                r["error"] = abs(r["total_force"] / limit - 1)
                runs.append(r)
            save()
    return {"limit": limit, "order": order, "references": refs, "runs": runs}


def pareto(runs):
    """The runs no other run beats in both time and error."""
    front, best = [], math.inf
    for r in sorted(runs, key=lambda r: (r["wall_seconds"], r["error"])):
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def cheapest(runs, target):
    """The fastest run within the target whose level is too: a loose tolerance
    whose stopping error happens to cancel the level's discretisation error is
    luck, not a setting to recommend."""
    level_error = {}
    for r in runs:
        if r["tolerance"] == min(t["tolerance"] for t in runs if t["level"] == r["level"]):
            level_error[r["level"]] = r["error"]
    ok = [r for r in runs if r["error"] <= target and level_error[r["level"]] <= target]
    return min(ok, key=lambda r: r["wall_seconds"]) if ok else None


def plot(engine, result):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    markers = dict(zip(ENGINES[engine]["schemes"], "osD^"))
    for scheme, marker in markers.items():
        mine = [r for r in result["runs"] if r["scheme"] == scheme]
        ax.scatter([r["wall_seconds"] for r in mine], [max(r["error"], 1e-9) for r in mine],
                   marker=marker, label=scheme, alpha=0.7)
    refs = result["references"]
    ax.scatter([r["wall_seconds"] for r in refs], [max(r["error"], 1e-9) for r in refs], marker="x",
               color="k", label="references (tolerance 1e-10)")
    front = pareto(result["runs"])
    ax.plot([r["wall_seconds"] for r in front], [max(r["error"], 1e-9) for r in front], "k-",
            lw=1, label="Pareto front")
    for target in TARGETS:
        ax.axhline(target, color="grey", lw=0.5, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("|F / F_limit - 1|")
    ax.set_title(ENGINES[engine]["title"])
    ax.legend(fontsize=8)
    fig.tight_layout()
    name = f"tradeoff_{engine}.png"
    fig.savefig(os.path.join(HERE, name), dpi=110)
    plt.close(fig)
    return name


def report(engine, result, lines):
    spec = ENGINES[engine]
    refs = ", ".join(f"{r['level']}: {r['total_force']:.10g}" for r in result["references"])
    lines += [f"## {spec['title']}", "",
              f"Scene prm/{spec['scene']}. Limit F = {result['limit']:.10g} by Richardson from "
              f"{refs} (conjugate gradient, relative tolerance {REFERENCE_TOLERANCE:g}), "
              f"observed order {result['order']:.2f}.", "",
              f"![error against time]({plot(engine, result)})", "",
              "The cheapest run whose force, and whose level's force at the tightest "
              "tolerance, are both within the target (the reference runs count too):", "",
              "| force within | cheapest run | wall s | error |", "|---|---|---|---|"]
    for target in TARGETS:
        r = cheapest(result["runs"] + result["references"], target)
        lines.append(f"| {target:.2%} | " + (
            f"{r['level']}, {r['scheme']}, tolerance {r['tolerance']:g} | {r['wall_seconds']:.3g} | "
            f"{r['error']:.2e} |" if r else "not reached by any run of the sweep | - | - |"))
    lines += ["", "The stopping error: |F(tolerance) / F(1e-06) - 1| / tolerance on the same level, "
              "the worst over the levels (tolerances 1e-2 ... 1e-4). The local rule stops when "
              "the pressure's change is small, and a scheme with a small step changes little "
              "while still far from the answer:", "",
              "| scheme | worst stopping error / tolerance |", "|---|---|"]
    for scheme in spec["schemes"]:
        worst = 0
        for level in dict.fromkeys(r["level"] for r in result["runs"]):
            mine = {r["tolerance"]: r["total_force"] for r in result["runs"]
                    if r["level"] == level and r["scheme"] == scheme}
            worst = max([worst] + [abs(f / mine[1e-6] - 1) / t for t, f in mine.items() if t >= 1e-4])
        lines.append(f"| {scheme} | {worst:.2f} |")
    lines += ["", "The Pareto front (no run is both faster and more accurate):", "",
              "| level | scheme | tolerance | iterations | wall s | error |", "|---|---|---|---|---|---|"]
    for r in pareto(result["runs"]):
        lines.append(f"| {r['level']} | {r['scheme']} | {r['tolerance']:g} | {r['iterations']} | "
                     f"{r['wall_seconds']:.3g} | {r['error']:.2e} |")
    lines += ["", "Every run (iterations / wall s / error):", "",
              "| level | " + spec["size"] + " | scheme | " +
              " | ".join(f"tol {t:g}" for t in TOLERANCES) + " |",
              "|---|---|---|" + "---|" * len(TOLERANCES)]
    for level in dict.fromkeys(r["level"] for r in result["runs"]):
        for scheme in spec["schemes"]:
            mine = [r for r in result["runs"] if r["level"] == level and r["scheme"] == scheme]
            lines.append(f"| {level} | {mine[0][spec['size']]} | {scheme} | " + " | ".join(
                f"{r['iterations']} / {r['wall_seconds']:.2g} / {r['error']:.1e}" for r in mine) + " |")
    lines.append("")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--cache", default=os.path.join(HERE, "runs.json"))
    parser.add_argument("--engine", choices=("halfspace", "fem", "both"), default="both")
    arguments = parser.parse_args()
    cache = {}
    if os.path.exists(arguments.cache):
        with open(arguments.cache) as f:
            cache = json.load(f)

    def save():
        with open(arguments.cache + ".part", "w") as f:
            json.dump(cache, f, indent=1, sort_keys=True)
        os.replace(arguments.cache + ".part", arguments.cache)

    engines = ("halfspace", "fem") if arguments.engine == "both" else (arguments.engine,)
    results = {e: measure_engine(cache, arguments.build, e, save) for e in engines}
    lines = ["# The speed/accuracy trade", "",
             f"Made by `benchmarks/tradeoff/run.py` on {platform.node()} ({os.cpu_count()} cores, one "
             "rank); the runs are kept in tradeoff_runs.json. Error: the total force against "
             "the model's own limit (the grid or mesh refined without end), so it measures the "
             "discretisation and the stopping rule, not the model (the half-space sphere "
             "differs from Hertz's paraboloid by 1.6 %, the finite block from the half-space "
             "by 10 %). Wall time: summary.json's wall_seconds, from reading the scene to "
             "writing the summary (the process's start, MPI's included, about 0.9 s here, "
             "is not). The machine is shared and noisy: compare times within a table, and "
             "trust factors, not digits. How to pick "
             "settings for a requested error: doc/accuracy.md.", ""]
    for engine, result in results.items():
        report(engine, result, lines)
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote benchmarks/tradeoff/README.md")


if __name__ == "__main__":
    main()
