#!/usr/bin/python3
"""The FEM body's elastic solves: cheaper with the projected start, and as
accurate as strict ones (doc/theory.md section 8).

  check_linear_cost.py DC SCENE OUT --at-most F [--tolerance T] [--mpi N] [--set ...]

Three runs of SCENE: as set (the projected start, the load-scaled
tolerance), with Body/Finite element/Start vectors = 0 (every solve from
zero), and a reference whose every solve is strict (start vectors 0, linear
tolerance 1e-12, so nothing is relaxed that matters). Asserted: the first
run's CG iterations over all solves are at most F times the second's; all
three converge in the same number of iterations; the total force and the
contact area of the first two agree with the reference to T relative.
"""
import argparse
import os
import shutil
import subprocess
import sys
import dualcontact

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("dc")
parser.add_argument("scene")
parser.add_argument("out")
parser.add_argument("--at-most", type=float, required=True)
parser.add_argument("--tolerance", type=float, default=1e-7)
parser.add_argument("--mpi", type=int, default=1)
parser.add_argument("--set", action="append", default=[])
args = parser.parse_args()

STRICT = ["Body/Finite element/Start vectors=0", "Body/Finite element/Linear solver tolerance=1e-12"]


def run(name, settings):
    out = os.path.join(args.out, name)
    shutil.rmtree(out, ignore_errors=True)
    cmd = [args.dc, "--output", out, "--set", "Output/Write VTU=false"]
    for s in args.set + settings:
        cmd += ["--set", s]
    if args.mpi > 1:
        cmd = ["mpirun", "-np", str(args.mpi), "--oversubscribe"] + cmd
    subprocess.run(cmd + [args.scene], stdout=subprocess.DEVNULL, check=True)
    return dualcontact.load_summary(os.path.join(out, "summary.json"))


runs = {"projected": run("projected", []),
        "from zero": run("from_zero", ["Body/Finite element/Start vectors=0"]),
        "strict": run("strict", STRICT)}
bad = []
for name, s in runs.items():
    print(f"{name:10s}: {s['iterations']} iterations, {s['elastic_solves']} solves, "
          f"{s['linear_iterations']} CG iterations ({s['first_solve_iterations']} in the first), "
          f"force {s['total_force']:.12g}, area {s['contact_area']:.12g}")
    if not s["converged"]:
        bad.append(f"{name}: did not converge")
    if s["iterations"] != runs["strict"]["iterations"]:
        bad.append(f"{name}: {s['iterations']} iterations, the strict run {runs['strict']['iterations']}")
    for key in ("total_force", "contact_area"):
        ref = runs["strict"][key]
        if abs(s[key] - ref) > args.tolerance * abs(ref):
            bad.append(f"{name}: {key} {s[key]} against the strict run's {ref}")
ratio = runs["projected"]["linear_iterations"] / runs["from zero"]["linear_iterations"]
print(f"CG iterations, projected start over from zero: {ratio:.2f} (at most {args.at_most})")
if ratio > args.at_most:
    bad.append(f"the projected start saves too little: {ratio:.2f} of the CG iterations")
print("\n".join("FAILED: " + m for m in bad) if bad else "cheaper and as accurate")
sys.exit(1 if bad else 0)
