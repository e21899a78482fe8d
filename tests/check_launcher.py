#!/usr/bin/python3
"""The `dualcontact` command answers --version and --help itself:

  check_launcher.py DC

- the same text as the solver's (dualcontact-solver next to it);
- without deal.II, Trilinos or MPI among its libraries (ldd), which is what
  makes it start in a millisecond;
- under mpirun on two ranks, printed once, as the solver does.
"""
import os
import subprocess
import sys

dc = sys.argv[1]
solver = os.path.join(os.path.dirname(dc), "dualcontact-solver")
failures = []


def expect(ok, message):
    print(("ok      " if ok else "FAILED  ") + message)
    if not ok:
        failures.append(message)


def output(command):
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout


for flag in ("--version", "--help"):
    mine, theirs = output([dc, flag]), output([solver, flag])
    expect(mine == theirs and mine[0] == 0 and mine[1], f"{flag}: the solver's text and status")
libraries = subprocess.run(["ldd", dc], capture_output=True, text=True).stdout
heavy = [line.split()[0] for line in libraries.splitlines() if any(w in line for w in ("deal", "trilinos", "mpi"))]
expect(not heavy, f"the launcher loads no deal.II, Trilinos or MPI library ({heavy})")
status, text = output(["mpirun", "-np", "2", dc, "--version"])
expect(status == 0 and text.count("dualcontact ") == 1, f"two ranks print it once: {text.strip()!r}")
print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
