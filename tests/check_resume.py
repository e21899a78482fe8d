#!/usr/bin/python3
"""An interrupted run resumed with --resume ends at the uninterrupted answer.

  check_resume.py DC SCENE REFERENCE OUT --interrupt cap:K|rolling-cap:K|signal:K
                  [--mpi N] [--same-iterations] [--tolerance T] [--set ...]

The run writes a checkpoint every iteration (Output/Checkpoint interval = 0)
and is stopped by the iteration cap K (exit 3), by the rolling step cap K
while marching (exit 3), or by SIGTERM once its history has K rows. `dualcontact --resume OUT` must then converge to the
reference's force, pressures and contact area (and, for a memoryless scheme,
after the same number of iterations), keep the history rows from before
the checkpoint, and remove the checkpoint when it converges. REFERENCE is
the uninterrupted run's summary.json, or "run" to make it here (same
settings, same ranks, into OUT_reference).
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import time
import dualcontact

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("dc")
parser.add_argument("scene")
parser.add_argument("reference")
parser.add_argument("out")
parser.add_argument("--interrupt", required=True)
parser.add_argument("--mpi", type=int, default=1)
parser.add_argument("--same-iterations", action="store_true")
parser.add_argument("--tolerance", type=float, default=1e-8)
parser.add_argument("--set", action="append", default=[])
args = parser.parse_args()
how, count = args.interrupt.split(":")
count = int(count)


def command(extra):
    cmd = [args.dc] + extra
    for s in args.set:
        cmd += ["--set", s]
    if args.mpi > 1:
        cmd = ["mpirun", "-np", str(args.mpi), "--oversubscribe"] + cmd
    return cmd


def children(parent):
    """The processes whose parent is @p parent, from /proc (no procps needed)."""
    found = []
    for entry in os.listdir("/proc"):
        try:
            stat = open(f"/proc/{entry}/stat").read()
        except (OSError, ValueError):
            continue
        # "pid (name) state ppid ...": the name may hold spaces, so split after ")".
        if entry.isdigit() and int(stat.rsplit(")", 1)[1].split()[1]) == parent:
            found.append(int(entry))
    return found


def fail(message):
    sys.exit("FAILED: " + message)


if args.reference == "run":
    reference_out = args.out.rstrip("/") + "_reference"
    shutil.rmtree(reference_out, ignore_errors=True)
    subprocess.run(command(["--output", reference_out, "--set", "Output/Write VTU=false", args.scene]),
                   stdout=subprocess.DEVNULL, check=True)
    args.reference = os.path.join(reference_out, "summary.json")
shutil.rmtree(args.out, ignore_errors=True)
first = ["--output", args.out, "--set", "Output/Checkpoint interval=0", "--set", "Output/Write VTU=false"]
history = os.path.join(args.out, "history.csv")
CAPS = {"cap": "Solver/Maximum iterations", "rolling-cap": "Loading/Rolling/Maximum steps"}
if how in CAPS:
    status = subprocess.run(command(first + ["--set", f"{CAPS[how]}={count}", args.scene]),
                            stdout=subprocess.DEVNULL).returncode
    if status != 3:
        fail(f"the capped run exited {status}, expected 3 (not converged)")
else:
    run = subprocess.Popen(command(first + [args.scene]), stdout=subprocess.DEVNULL)
    while run.poll() is None:
        rows = sum(1 for _ in open(history)) - 1 if os.path.exists(history) else 0
        if rows >= count and os.path.exists(os.path.join(args.out, "checkpoint.txt")):
            # The ranks themselves (mpirun passes a signal on only slowly).
            for pid in (children(run.pid) if args.mpi > 1 else [run.pid]):
                os.kill(pid, signal.SIGTERM)
            break
        time.sleep(0.01)
    status = run.wait()
    if status == 0:
        fail(f"the run ended before it had {count} history rows: make the interruption earlier")
rows_before = sum(1 for _ in open(history)) - 1
if not os.path.exists(os.path.join(args.out, "checkpoint.txt")):
    fail("the interrupted run left no checkpoint.txt")

resume = ["--resume", args.out, "--set", "Solver/Maximum iterations=100000",
          "--set", "Loading/Rolling/Maximum steps=2000"]
status = subprocess.run(command(resume), stdout=subprocess.DEVNULL).returncode
if status != 0:
    fail(f"the resumed run exited {status}")
a = dualcontact.load_summary(args.reference)
b = dualcontact.load_summary(os.path.join(args.out, "summary.json"))
bad = []
optional = ["tangential_force_x", "tangential_force_y", "stick_area", "slip_area"]
for key in ["total_force", "max_pressure", "centre_pressure", "contact_area", "depth"] + \
        [k for k in optional if k in a and k in b]:
    # Relative to the key's own size; a tangential force that is zero by
    # symmetry is held against the normal force instead.
    # Never below the round-off of a sum over the contact points (1e-13 of
    # the normal force): a resumed Newton step takes another path to the
    # same answer, and a zero's round-off differs.
    scale = max(abs(a[key]), 1e-6 * abs(a["total_force"]))
    if abs(a[key] - b[key]) > max(args.tolerance * scale, 1e-13 * abs(a["total_force"])):
        bad.append(f"{key}: {a[key]} uninterrupted, {b[key]} resumed")
if args.same_iterations and a["iterations"] != b["iterations"]:
    bad.append(f"iterations: {a['iterations']} uninterrupted, {b['iterations']} resumed")
if not b["converged"]:
    bad.append("the resumed run did not converge")
if os.path.exists(os.path.join(args.out, "checkpoint.txt")):
    bad.append("the converged resumed run left its checkpoint")
# The step in progress at the checkpoint is done again and counted once.
if a.get("loading") != "force" and a.get("load_steps") != b.get("load_steps"):
    bad.append(f"load_steps: {a.get('load_steps')} uninterrupted, {b.get('load_steps')} resumed")
last_load_step = int(open(history).readlines()[-1].split(",")[1])
if last_load_step != b.get("load_steps"):
    bad.append(f"history.csv's last load_step is {last_load_step}, summary.json's load_steps {b.get('load_steps')}")
numbers = [int(line.split(",")[0]) for line in open(history).readlines()[1:]]
if numbers != list(range(numbers[0], numbers[0] + len(numbers))):
    bad.append("history.csv's iterations are not one unbroken count")
if len(numbers) < min(rows_before, count):
    bad.append(f"history.csv lost rows: {len(numbers)} after resuming, {rows_before} before")
again = subprocess.run(command(["--resume", args.out]), capture_output=True, text=True)
if again.returncode != 2 or "no checkpoint to resume from" not in again.stderr:
    bad.append(f"resuming the finished run again: exit {again.returncode}, {again.stderr.strip()!r}")
print("\n".join(bad) if bad else
      f"interrupted ({how} after {count}), resumed: the uninterrupted answer "
      f"({b['iterations']} iterations, force {b['total_force']:.10g})")
sys.exit(1 if bad else 0)
