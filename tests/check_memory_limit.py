#!/usr/bin/python3
"""A grid whose run cannot be had (M = 4096, about 4.5 GB, under a 1.5 GB
address-space limit) is refused with a message naming the entry and the
memory it needs (exit 2): before anything of the grid's size is made when
the estimate exceeds the address space left, else when the operator's
allocation fails after saying how much it is about to build; it used to end
in a segmentation fault, later in an out-of-memory exit while making the
contact points. Friction counts its scheme's own vectors: Cattaneo-Mindlin at
M = 1024 with the semismooth Newton step (GMRES's Krylov basis, about 4 KB
per cell) is refused under a 3 GB limit, needing more than 4000 MB; counted
as a frictionless scheme's it was estimated at under 1000 MB and let through.

  check_memory_limit.py DUALCONTACT TOP
"""
import os
import re
import resource
import subprocess
import sys

dc, top = sys.argv[1], sys.argv[2]
limit = 1500 * 1024 * 1024


def run_limited(m, scene, bytes_=limit):
    def limited():
        resource.setrlimit(resource.RLIMIT_AS, (bytes_, bytes_))

    return subprocess.run([dc, "--output", os.path.join(os.path.dirname(dc), "memory_limit_out"),
                           "--set", f"Body/Half-space/Grid cells per side={m}",
                           os.path.join(top, "prm", scene)],
                          preexec_fn=limited, capture_output=True, text=True, timeout=600)


try:
    run = run_limited(4096, "ball_halfspace.prm")
except (ValueError, OSError) as e:
    print(f"SKIPPED: cannot limit the address space here ({e})")
    sys.exit(0)
print(run.stdout[-400:], run.stderr[-400:])
# Refused before it is built (the estimate against the address space left),
# or when the allocation failed after "4096 x 4096 cells, about ... MB".
named = re.search(r"entry 'Body/Half-space/Grid cells per side': 4096 needs about [0-9]+ MB per rank "
                  r"\(the influence operator 768 MB, the iteration's fields the rest\)", run.stderr)
before = "more than the" in run.stderr and "this run may still take" in run.stderr
after = "4096 x 4096 cells, about" in run.stdout and "that much memory could not be had" in run.stderr
ok = run.returncode == 2 and named and (before or after)
if not ok and "MPI rank(s)" not in run.stdout:
    # It never reached the operator: the libraries alone want more here.
    print(f"SKIPPED: the program does not start under a {limit >> 20} MB limit on this machine")
    sys.exit(0)
print("refused as expected" if ok else f"FAIL: exit {run.returncode}")
# 3 GB: room for the friction scene as a frictionless scheme's fields would
# count it (under 1000 MB), not for what its Newton step holds.
friction = run_limited(1024, "cattaneo_mindlin.prm", 3000 * 1024 * 1024)
print(friction.stderr[-400:])
needs = re.search(r"entry 'Body/Half-space/Grid cells per side': 1024 needs about ([0-9]+) MB per rank", friction.stderr)
counted = friction.returncode == 2 and needs is not None and int(needs.group(1)) > 4000 and "more than the" in friction.stderr
print("friction: refused with its scheme's vectors counted" if counted else f"FAIL: friction exit {friction.returncode}")
sys.exit(0 if ok and counted else 1)
