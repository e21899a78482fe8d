#!/usr/bin/python3
"""check_rerun.py DUALCONTACT SCENE OUT: what a run leaves in its output
directory stands on its own.
  - OUT/input.prm is the scene file as given, byte for byte;
  - OUT/parameters.prm reruns as it stands, from another folder (its mesh
    file was made absolute), to the same answer;
  - the rerun goes into a directory holding an earlier run's files and one
    of the user's: the earlier results are removed (and said so), the
    user's file is kept."""
import os
import subprocess
import sys
import dualcontact

program, scene, out = sys.argv[1:4]
if open(os.path.join(out, "input.prm"), "rb").read() != open(scene, "rb").read():
    sys.exit("input.prm is not the scene file")
rerun = os.path.join(out, "rerun")
os.makedirs(rerun, exist_ok=True)
stale = ["profile_iteration_9999.csv", "volume_00.7.vtu", "history.csv"]
for name in stale + ["notes.txt"]:
    open(os.path.join(rerun, name), "w").write("from before\n")
run = subprocess.run([program, "--output", rerun, "parameters.prm"], cwd=out,
                     capture_output=True, text=True)
print(run.stdout + run.stderr)
if run.returncode != 0:
    sys.exit(f"parameters.prm does not rerun (exit {run.returncode})")
if "removed 3 result file(s) of an earlier run" not in run.stdout:
    sys.exit("the removal of the earlier results is not reported")
for name in stale[:2]:
    if os.path.exists(os.path.join(rerun, name)):
        sys.exit(f"the earlier run's {name} is still there")
if open(os.path.join(rerun, "history.csv")).read() == "from before\n":
    sys.exit("history.csv is the earlier one")
if not os.path.exists(os.path.join(rerun, "notes.txt")):
    sys.exit("the user's notes.txt was removed")
a, b = (dualcontact.load_summary(os.path.join(d, "summary.json"))["total_force"] for d in (out, rerun))
print(f"force {a} first, {b} rerun")
sys.exit(0 if a == b else 1)
