#!/usr/bin/python3
"""A scheme's iteration count stays under a bound on three or more mesh levels,
and it reaches the reference scheme's answer on each.

  check_iteration_bound.py DC SCENE OUT --entry E --levels L1 L2 L3
      --scheme S --reference-scheme R --bound B0 (--per-doubling B1 | --per-level B1)
      [--tolerance T] [--mpi N] [--solves-per-iteration F] [--set ...]

Entry E takes each level; the bound at level L is B0 + B1 log2(L / L1) for
grid sizes (Body/Half-space/Grid cells per side), B0 + B1 (L - L1) for
refinement counts (Body/Finite element/Global refinements). The reference runs with the same
settings; the total force and the contact area must agree to T relative.
With --solves-per-iteration, a finite body's elastic solves, less the first
evaluation and the preconditioner's fit, stay at most F per iteration (a
scheme that evaluates every iterate and applies the operator once more makes 2).
With --cold-solves C, the CG iterations of all its elastic solves stay at
most C times those of one cold solve: the reference run's first, a full
solve from zero (the scheme's own first may be a loose one). That is the
contact solve's cost in cold solves, a count machine noise cannot move.
Not asserted where the cold solve takes fewer than 3 CG iterations (on a
mesh the AMG's coarse level solves whole, a ratio to 1 says nothing).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import dualcontact

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("dc")
parser.add_argument("scene")
parser.add_argument("out")
parser.add_argument("--entry", required=True)
parser.add_argument("--levels", type=int, nargs="+", required=True)
parser.add_argument("--scheme", required=True)
parser.add_argument("--reference-scheme", required=True)
parser.add_argument("--bound", type=float, required=True)
step = parser.add_mutually_exclusive_group(required=True)
step.add_argument("--per-doubling", type=float)
step.add_argument("--per-level", type=float)
parser.add_argument("--tolerance", type=float, default=1e-7)
parser.add_argument("--mpi", type=int, default=1)
parser.add_argument("--solves-per-iteration", type=float)
parser.add_argument("--cold-solves", type=float)
parser.add_argument("--set", action="append", default=[])
args = parser.parse_args()


def run(scheme, level):
    out = os.path.join(args.out, f"{scheme.replace(' ', '_')}_{level}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [args.dc, "--output", out, "--set", f"Solver/Scheme={scheme}", "--set", f"{args.entry}={level}",
           "--set", "Output/Write VTU=false"]
    for s in args.set:
        cmd += ["--set", s]
    if args.mpi > 1:
        cmd = ["mpirun", "-np", str(args.mpi), "--oversubscribe"] + cmd
    subprocess.run(cmd + [args.scene], stdout=subprocess.DEVNULL, check=True)
    return dualcontact.load_summary(os.path.join(out, "summary.json"))


bad = []
for level in args.levels:
    a, b = run(args.scheme, level), run(args.reference_scheme, level)
    bound = args.bound + (args.per_doubling * math.log2(level / args.levels[0]) if args.per_level is None
                          else args.per_level * (level - args.levels[0]))
    print(f"{args.entry} = {level}: {a['iterations']} iterations (bound {bound:.1f}), "
          f"'{args.reference_scheme}' {b['iterations']}; force {a['total_force']:.12g} "
          f"against {b['total_force']:.12g}")
    if not a["converged"]:
        bad.append(f"level {level}: '{args.scheme}' did not converge")
    if args.solves_per_iteration is not None:
        extra = a["elastic_solves"] - 2
        print(f"  {a['elastic_solves']} elastic solves: {extra / a['iterations']:.2f} per iteration "
              f"besides the first evaluation and the fit (at most {args.solves_per_iteration})")
        if extra > args.solves_per_iteration * a["iterations"]:
            bad.append(f"level {level}: {a['elastic_solves']} elastic solves in {a['iterations']} iterations")
    if args.cold_solves is not None:
        ratio = a["linear_iterations"] / b["first_solve_iterations"]
        unit = b["first_solve_iterations"] >= 3
        print(f"  {a['linear_iterations']} CG iterations, {ratio:.2f} times the cold solve's "
              f"{b['first_solve_iterations']} "
              f"({f'at most {args.cold_solves}' if unit else 'not asserted: too few to be a unit'})")
        if unit and ratio > args.cold_solves:
            bad.append(f"level {level}: {ratio:.2f} cold solves, over {args.cold_solves}")
    if a["iterations"] > bound:
        bad.append(f"level {level}: {a['iterations']} iterations, over the bound {bound:.1f}")
    for key in ("total_force", "contact_area"):
        if abs(a[key] - b[key]) > args.tolerance * abs(b[key]):
            bad.append(f"level {level}: {key} {a[key]} against the reference's {b[key]}")
print("\n".join("FAILED: " + m for m in bad) if bad else "within the bound on every level")
sys.exit(1 if bad else 0)
