#!/usr/bin/python3
"""check_tet_convergence.py DUALCONTACT TOP REFERENCE.json OUT: linear
tetrahedra converge to the hexahedral answer. Runs prm/tet_block.prm with
P1 elements at gmsh size factors 1 and 0.5 (element sizes h and h/2) and
asserts that the force error against REFERENCE (tet_matches_hex, Q1
hexahedra) falls at least at rate 1 in h, and that both runs converge."""
import math
import os
import subprocess
import sys
import dualcontact

program, top, reference, out = sys.argv[1:5]
f_ref = dualcontact.load_summary(reference)["total_force"]
errors = []
for factor in (1, 0.5):
    directory = os.path.join(out, f"size_factor_{factor}")
    command = [program, "--output", directory,
               "--set", "Body/Finite element/Degree=1",
               "--set", f"Body/Finite element/Gmsh/Mesh size factor={factor}",
               os.path.join(top, "prm", "tet_block.prm")]
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout + run.stderr)
        sys.exit(f"the run at size factor {factor} failed ({run.returncode})")
    summary = dualcontact.load_summary(os.path.join(directory, "summary.json"))
    if not summary["converged"]:
        sys.exit(f"the run at size factor {factor} did not converge")
    error = summary["total_force"] / f_ref - 1
    errors.append(error)
    print(f"P1 tetrahedra, size factor {factor}: {summary['dofs']} dofs, force "
          f"{summary['total_force']:.6g} against {f_ref:.6g}: {error:+.2%}")
rate = math.log2(abs(errors[0]) / abs(errors[1]))
print(f"rate of the force error in h: {rate:.2f} (at least 1)")
sys.exit(0 if rate >= 1 else 1)
