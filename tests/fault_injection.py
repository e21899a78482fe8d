#!/usr/bin/python3
"""Faults thrown at a run, checking that no result is lost or left half-written.

  fault_injection.py full-disk DUALCONTACT TOP
      Runs the default scene into tmpfs mounts too small for all its files
      (several sizes): every file present is whole (summary.json parses,
      every CSV row complete, the VTU closed), no temporary is left behind,
      the exit status is 6 where a file is missing, and at one size at
      least summary.json was written and names the file that was not.
  fault_injection.py sigterm DUALCONTACT TOP
      Stops a run with SIGTERM, and one with SIGINT, while a result file is
      being written: no temporary is left behind, the files present are
      whole, and the process ends by the signal.
Prints SKIPPED (the test is then skipped) where tmpfs cannot be mounted.
"""
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import dualcontact


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def leftovers(directory):
    return glob.glob(os.path.join(directory, "**", "*.tmp.*"), recursive=True)


def whole(directory):
    """Every file that exists is complete; returns the summary or None."""
    summary = None
    for path in glob.glob(os.path.join(directory, "*")):
        name = os.path.basename(path)
        text = open(path, errors="replace").read()
        if name == "summary.json":
            summary = dualcontact.results.flatten(json.loads(text))  # raises on a cut file
        elif name.endswith(".csv") and name != "history.csv":
            lines = text.splitlines()
            width = len(lines[0].split(","))
            if not text.endswith("\n") or any(len(l.split(",")) != width for l in lines):
                fail(f"{name} is cut")
        elif name.endswith((".vtu", ".vti")) and "</VTKFile>" not in text:
            fail(f"{name} is cut")
    return summary


def full_disk(dc, top):
    scene = os.path.join(top, "prm", "ball_halfspace.prm")
    summary_but_missing = 0
    for size_kb in (24, 32, 40, 44, 48, 52, 56, 400):
        mount = tempfile.mkdtemp()
        if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kb}k", "tmpfs", mount],
                          stderr=subprocess.DEVNULL).returncode != 0:
            print("SKIPPED: cannot mount a tmpfs here (needs root)")
            sys.exit(0)
        try:
            out = os.path.join(mount, "out")
            run = subprocess.run([dc, "--output", out, scene], capture_output=True, text=True)
            left = leftovers(mount)
            summary = whole(out)
            files = sorted(os.listdir(out))
            print(f"{size_kb:4d} kB: exit {run.returncode}, files {files}")
            if left:
                fail(f"temporaries left behind: {left}")
            complete = "surface.vti" in files and summary is not None
            if complete and run.returncode != 0:
                fail(f"all files written, yet exit {run.returncode}: {run.stderr}")
            if not complete and run.returncode != 6:
                fail(f"a file is missing, yet exit {run.returncode} (expected 6): {run.stderr}")
            if summary is not None and "surface.vti" not in files:
                if not any("surface.vti" in w for w in dualcontact.warning_messages(summary)):
                    fail("summary.json does not say that surface.vti is missing")
                summary_but_missing += 1
        finally:
            subprocess.run(["umount", mount])
            os.rmdir(mount)
    if summary_but_missing == 0:
        fail("no size gave a summary without the VTU file: the test did not test it")


def sigterm(dc, top):
    """Send the signal once a temporary file exists: mid-write, for certain."""
    scene = os.path.join(top, "prm", "ball_halfspace.prm")
    for sig in (signal.SIGTERM, signal.SIGINT):
        out = tempfile.mkdtemp()
        # One iteration on a large grid: the run is quick to reach its
        # long VTU write (exit 3, but the fields are written).
        run = subprocess.Popen([dc, "--output", out,
                                "--set", "Body/Half-space/Grid cells per side=256",
                                "--set", "Solver/Maximum iterations=1",
                                "--set", "Solver/Step size meaning=absolute",
                                "--set", "Solver/Step size=1", scene],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        caught = []
        deadline = time.time() + 60
        while not caught and run.poll() is None and time.time() < deadline:
            caught = leftovers(out)
            time.sleep(0.005)
        if not caught:
            run.kill()
            fail("never saw a temporary file being written")
        run.send_signal(sig)
        status = run.wait()
        left = leftovers(out)
        print(f"{signal.Signals(sig).name} while writing {os.path.basename(caught[0])}: "
              f"status {status}, temporaries left {left}")
        if left:
            fail(f"temporaries left behind: {left}")
        if status != -sig:
            fail(f"the process did not end by the signal (status {status})")
        whole(out)


if __name__ == "__main__":
    {"full-disk": full_disk, "sigterm": sigterm}[sys.argv[1]](sys.argv[2], sys.argv[3])
