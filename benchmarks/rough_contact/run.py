#!/usr/bin/python3
"""Real contact area against load on a rough periodic surface, and the
area-load constant kappa, as the grid is refined.

  PYTHONPATH=python benchmarks/rough_contact/run.py [BUILD_DIR] [--sizes 64 128 256 512]

The scene (rough.prm beside this file): one period L = 1 of a self-affine
random surface (Hurst 0.8, rms slope h' = 0.1, roll-off L/4, short cut-off
L/32, seed 1) on the periodic half-space (G = 1, nu = 0.3), the grid and the
surface's points set together to M, so that every M samples the same
surface (the generator's coefficients depend on the seed and the frequency
alone). A force sweep presses it with the mean pressures
p / (E* h') = 0.0025 ... 0.04, each load warm-started from the last; kappa =
(A / A0) / (p / (E* h')). The table is printed as it goes and written to
benchmarks/rough_contact/README.md.
"""
import argparse
import os
import platform
import time

import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "rough.prm")
G, NU, SLOPE, SIDE, SHORTEST = 1.0, 0.3, 0.1, 1.0, 1 / 32
E_STAR = 2 * G / (1 - NU)
LOADS = [0.0025, 0.005, 0.01, 0.02, 0.04]  # p / (E* h')
PERSSON, BGT = (8 / 3.141592653589793) ** 0.5, (2 * 3.141592653589793) ** 0.5


def study(m):
    forces = [load * E_STAR * SLOPE * SIDE**2 for load in LOADS]
    settings = {"Body/Half-space/Grid cells per side": m, "Stamp/Random surface/Points per side": m,
                "Loading/Sweep/Quantity": "force", "Loading/Sweep/Values": forces}
    start = time.monotonic()
    result = dualcontact.run(SCENE, settings)
    seconds = time.monotonic() - start
    rows = result.sweep
    kappas = [(row["contact_area"] / SIDE**2) / load for row, load in zip(rows, LOADS)]
    gaps = [row["mean_gap"] for row in rows]
    iterations = sum(int(row["iterations"]) for row in rows)
    return kappas, gaps, iterations, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("build", nargs="?", default="build")
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256, 512])
    args = parser.parse_args()
    os.environ.setdefault("DUALCONTACT", os.path.join(os.path.abspath(args.build), "dualcontact"))
    head = ("| M | points per shortest wave | " + " | ".join(f"kappa at p/(E* h') = {l}" for l in LOADS) +
            " | mean gap at the smallest load | iterations | whole run |")
    lines = [head, "|" + "---|" * (5 + len(LOADS))]
    print(head, flush=True)
    for m in args.sizes:
        kappas, gaps, iterations, seconds = study(m)
        row = (f"| {m} | {m * SHORTEST / SIDE:g} | " + " | ".join(f"{k:.3f}" for k in kappas) +
               f" | {gaps[0]:.4g} | {iterations} | {seconds:.1f} s |")
        lines.append(row)
        print(row, flush=True)
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write(README.format(table="\n".join(lines), machine=platform.node() or "this machine",
                              persson=PERSSON, bgt=BGT))
    print(f"written to {os.path.relpath(os.path.join(HERE, 'README.md'))}")


README = """# Rough contact: real area against load, and kappa

`make benchmark-rough-contact` (or `PYTHONPATH=python
benchmarks/rough_contact/run.py build`) presses one period of a self-affine
random surface (Hurst 0.8, rms slope h' = 0.1, roll-off L/4, short cut-off
L/32, seed 1; `rough.prm`) into the periodic half-space with a force sweep
of five mean pressures, on grids of M x M cells with the surface sampled at
the same M (every M samples the same surface). kappa = (A / A0) E* h' / p,
the constant of the area's proportionality to the load
(doc/theory.md, section 12); the theories bound it by Persson's
sqrt(8/pi) = {persson:.3f} and Bush, Gibson and Thomas's sqrt(2 pi) =
{bgt:.3f}. One run per row (the whole sweep), whole process, on {machine}.

{table}

Read it so:
- along a row, kappa changes little with the load: the real area is close
  to proportional to the load at these small loads (the smallest load has
  the fewest contact spots, and the most scatter);
- down a column, kappa falls as the grid resolves the shortest wave with
  more points: a coarse grid overestimates the area of each spot; its
  change from one row to the next shrinks as M grows.
- The times are whole runs of the five-load sweep, one process each; the
  iteration counts add up the five loads' outer force searches.
"""

if __name__ == "__main__":
    main()
