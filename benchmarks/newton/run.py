#!/usr/bin/python3
"""The semismooth Newton step for friction beside Anderson and first order.

  benchmark_newton.py [BUILD_DIR] [--max-m 128] [--fem]

For Cattaneo-Mindlin (prm/cattaneo_mindlin.prm) and the paper's rolling scene
(prm/rolling_paper.prm) on the half-space at M = 16 ... max-m, and with --fem
for the finite-body scenes (prm/cattaneo_block.prm, rolling_block.prm,
cattaneo_strip.prm, carter_strip.prm), each scheme's
iterations, operator applications (on a finite body, elastic solves), the
contact solve's seconds and the whole process's wall time (fields off), and
its answer: F_x/(f P) and the stick area. Prints each row as it is measured
and writes the table to benchmarks/newton/README.md.
"""
import argparse
import os
import platform
import tempfile
import time

import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
SCHEMES = ["semismooth newton", "anderson", "first order"]


def run(build, scene, settings):
    """One run; its summary and the whole process's wall time."""
    os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
    with tempfile.TemporaryDirectory() as out:
        overrides = dict(s.split("=", 1) for s in settings)
        start = time.monotonic()
        result = dualcontact.run(os.path.join(TOP, scene), dict({"Output/Write VTU": False}, **overrides),
                                 output=out, check=False)
        summary = result.summary
        summary["whole_seconds"] = time.monotonic() - start
        summary["exit"] = result.status
        return summary


def row(scene, level, scheme, s):
    applications = s.get("elastic_solves", s.get("operator_applications"))
    ratio = s.get("tangential_force_ratio", float("nan"))
    return (f"| {scene} | {level} | {scheme} | {s['iterations']} | {applications} | "
            f"{s['contact_solve_seconds']:.3g} | {s['whole_seconds']:.3g} | {ratio:.6g} | "
            f"{s.get('stick_area', float('nan')):.6g} |" + ("" if s["exit"] == 0 else f" exit {s['exit']} |"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--max-m", type=int, default=128)
    parser.add_argument("--fem", action="store_true")
    args = parser.parse_args()

    header = ("| scene | M or mesh | scheme | iterations | applications (elastic solves) | "
              "contact solve s | whole run s | Q/(f P) | stick area |\n|---|---|---|---|---|---|---|---|---|")
    print(header, flush=True)
    rows = []
    cases = []
    m = 16
    while m <= args.max_m:
        for scene in ("prm/cattaneo_mindlin.prm", "prm/rolling_paper.prm"):
            cases.append((scene, m, [f"Body/Half-space/Grid cells per side={m}"]))
        m *= 2
    if args.fem:
        cases += [(f"prm/{name}.prm", "scene", [])
                  for name in ("cattaneo_block", "rolling_block", "cattaneo_strip", "carter_strip")]
    for scene, level, settings in cases:
        for scheme in SCHEMES:
            if scheme == "first order" and "rolling" in scene and (level == "scene" or level > 64):
                continue  # thousands of iterations: benchmarks/rolling/README.md has them
            s = run(args.build, scene, settings + [f"Solver/Scheme={scheme}"])
            line = row(os.path.basename(scene), level, scheme, s)
            print(line, flush=True)
            rows.append(line)

    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("# The semismooth Newton step for friction, measured\n\n")
        f.write("Written by `benchmarks/newton/run.py" + (" --fem" if args.fem else "") +
                f" --max-m {args.max_m}` on {platform.node()} ({os.cpu_count()} cores), one MPI rank. "
                "Applications: of the half-space's [B]; on a finite body, elastic solves. "
                "Whole run: the process's wall time with the default outputs, fields off. "
                "Q/(f P) is |F_x| / (f P).\n\n")
        f.write(header + "\n" + "\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
