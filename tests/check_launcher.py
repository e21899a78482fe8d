#!/usr/bin/python3
"""The `dualcontact` command answers --version and --help itself:

  check_launcher.py DC

- the same text as the solver's (dualcontact-solver next to it);
- without deal.II, Trilinos or MPI among its libraries (ldd), which is what
  makes it start in a millisecond;
- under mpirun on two ranks, printed once, as the solver does;
- it hands the solver the environment it prepares: huge pages for glibc's
  heap unless the user set that tunable, and Open MPI's ob1 layer for a
  single process unless OMPI_MCA_pml is set, none under an MPI launcher
  (a copy of the launcher beside a stand-in solver that prints them).
"""
import os
import shutil
import subprocess
import sys
import tempfile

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

with tempfile.TemporaryDirectory() as folder:
    launcher = os.path.join(folder, "dualcontact")
    shutil.copy(dc, launcher)
    stand_in = os.path.join(folder, "dualcontact-solver")
    with open(stand_in, "w") as f:
        f.write('#!/bin/sh\necho "pml=$OMPI_MCA_pml tunables=$GLIBC_TUNABLES"\n')
    os.chmod(stand_in, 0o755)
    clean = {k: v for k, v in os.environ.items()
             if not k.startswith(("OMPI_", "PMI", "GLIBC_TUNABLES"))}

    def seen(**extra):
        return subprocess.run([launcher, "scene.prm"], capture_output=True, text=True,
                              env=dict(clean, **extra)).stdout.strip()

    expect(seen() == "pml=ob1 tunables=glibc.malloc.hugetlb=1", f"one process: ob1 and huge pages ({seen()!r})")
    expect(seen(OMPI_MCA_pml="cm").startswith("pml=cm "), "a pml the user set is kept")
    expect(seen(OMPI_COMM_WORLD_SIZE="2").startswith("pml= "), "under an MPI launcher Open MPI chooses")
    expect(seen(GLIBC_TUNABLES="glibc.malloc.hugetlb=0").endswith("tunables=glibc.malloc.hugetlb=0"),
           "a hugetlb tunable the user set is kept")
print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
