#!/usr/bin/python3
"""What the README says a user will see, held to what the program does:

  check_readme.py DC TOP

- the default scene's screen lines (the block after "It prints") appear,
  as printed, in the output of `dualcontact prm/ball_halfspace.prm`;
- the ball-on-block counts ("converges in N dual iterations instead of M")
  are those of prm/ball_block.prm with conjugate gradients and with the
  first-order scheme;
- the test count ("(N tests,") is ctest's, in DC's build folder.

A change that moves one of these fails here until the README says the new
number.
"""
import os
import re
import subprocess
import sys
import tempfile

dc, top = sys.argv[1], sys.argv[2]
readme = open(os.path.join(top, "README.md")).read()
bad = []


def run(scene, *sets):
    with tempfile.TemporaryDirectory() as out:
        command = [dc, "--output", out, "--set", "Output/Write VTU=false"]
        for s in sets:
            command += ["--set", s]
        done = subprocess.run(command + [os.path.join(top, scene)], capture_output=True, text=True)
        return done.stdout


block = re.search(r"It prints[^\n]*\n\n```\n(.*?)```", readme, re.S)
if not block:
    bad.append("README: no printed block after 'It prints'")
else:
    printed = run("prm/ball_halfspace.prm")
    for line in block.group(1).splitlines():
        if line.strip() and line not in printed.splitlines():
            bad.append(f"README's default scene line not printed: {line!r}")

counts = re.search(r"converges in (\d+) dual iterations instead\s+of (\d+)", readme)
if not counts:
    bad.append("README: no ball_block iteration counts")
else:
    def iterations(*sets):
        found = re.search(r"converged after (\d+) iterations", run("prm/ball_block.prm", *sets))
        return found.group(1) if found else "none"
    cg, default = iterations("Solver/Scheme=conjugate gradient"), iterations("Solver/Scheme=first order")
    if (cg, default) != counts.groups():
        bad.append(f"README says {counts.group(1)} and {counts.group(2)} iterations on ball_block, "
                   f"the runs take {cg} and {default}")

tests = re.search(r"runs ctest \((\d+) tests", readme)
listed = subprocess.run(["ctest", "-N"], cwd=os.path.dirname(os.path.abspath(dc)), capture_output=True,
                        text=True).stdout
total = re.search(r"Total Tests: (\d+)", listed)
if not tests or not total or tests.group(1) != total.group(1):
    bad.append(f"README's test count {tests.group(1) if tests else None} is not ctest's "
               f"{total.group(1) if total else None}")

print("\n".join(bad) if bad else "the README's numbers are the program's")
sys.exit(1 if bad else 0)
