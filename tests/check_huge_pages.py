#!/usr/bin/python3
"""The dualcontact command asks glibc for transparent huge pages and keeps
what the user set (app/launcher.cc), on 1 and 2 ranks:

  - with GLIBC_TUNABLES unset the run sees glibc.malloc.hugetlb=1, and where
    the kernel lends huge pages on request ([madvise] or [always]) part of
    its memory is on them (summary.json: huge_page_mb > 0);
  - a user's other tunable is kept, the huge-page one added after it;
  - a user's glibc.malloc.hugetlb=0 is left alone, and where the kernel lends
    huge pages only on request none are used;
  - the exit status and the answer are the solver's.

  check_huge_pages.py DUALCONTACT TOP
"""
import json
import os
import subprocess
import sys
import tempfile

dc, top = sys.argv[1], sys.argv[2]
scene = os.path.join(top, "prm", "step42_cube.prm")


def thp_mode():
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            return f.read().split("[")[1].split("]")[0]
    except (OSError, IndexError):
        return "never"


def run(tunables, ranks=1):
    env = dict(os.environ)
    env.pop("GLIBC_TUNABLES", None)
    if tunables is not None:
        env["GLIBC_TUNABLES"] = tunables
    out = tempfile.mkdtemp()
    cmd = [dc, "--output", out, "--set", "Output/Write VTU=false", scene]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks)] + cmd
    result = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        print(result.stdout[-2000:], result.stderr[-2000:])
        sys.exit(f"FAIL: exit {result.returncode} with GLIBC_TUNABLES={tunables}")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["run"]["glibc_tunables"], s["timings"]["huge_page_mb"], s["solution"]["total_force"]


failures = []
mode = thp_mode()
print("transparent huge pages:", mode)
seen, huge, force = run(None)
print(f"unset: {seen!r}, {huge} MB on huge pages, force {force}")
if seen != "glibc.malloc.hugetlb=1":
    failures.append(f"unset: the run saw {seen!r}")
if mode != "never" and huge <= 0:
    failures.append("unset: no memory on huge pages")
seen, huge2, force2 = run(None, ranks=2)
print(f"unset, 2 ranks: {seen!r}, {huge2} MB on huge pages, force {force2}")
if seen != "glibc.malloc.hugetlb=1" or (mode != "never" and huge2 <= 0):
    failures.append(f"2 ranks: saw {seen!r}, {huge2} MB on huge pages")
seen, _, _ = run("glibc.malloc.tcache_count=7")
print(f"another tunable: {seen!r}")
if seen != "glibc.malloc.tcache_count=7:glibc.malloc.hugetlb=1":
    failures.append(f"another tunable: the run saw {seen!r}")
seen, huge0, force0 = run("glibc.malloc.hugetlb=0")
print(f"hugetlb=0: {seen!r}, {huge0} MB on huge pages, force {force0}")
if seen != "glibc.malloc.hugetlb=0":
    failures.append(f"hugetlb=0: the run saw {seen!r}")
if mode == "madvise" and huge0 != 0:
    failures.append(f"hugetlb=0: {huge0} MB on huge pages all the same")
if abs(force0 - force) > 1e-9 * abs(force) or abs(force2 - force) > 1e-6 * abs(force):
    failures.append(f"the force moved: {force} (1 rank), {force2} (2 ranks), {force0} (no huge pages)")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
