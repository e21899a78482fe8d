"""Running dualcontact from the tools: one scene, --set overrides, a fresh
output directory; returns the summary (and the final profile). Also the
tools' one Richardson extrapolation."""
import csv
import json
import math
import os
import subprocess
import tempfile
import summary_file  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def mpirun(ranks):
    """mpirun on @p ranks ranks. --oversubscribe only for more ranks than cores:
    with it Open MPI neither binds the ranks to cores nor lets a waiting rank
    spin, it yields the core, and every exchange then waits on the scheduler
    (on this 2-core machine the 107,811-dof step-42 scene took 2.3-2.8 s inside
    dualcontact on 2 ranks with it, 1.6-2.0 s without)."""
    return ["mpirun", "-np", str(ranks)] + (["--oversubscribe"] if ranks > (os.cpu_count() or 1) else [])


def run(build, scene, settings, ranks=1, profile=False):
    """Run prm/SCENE with the {entry: value} overrides (VTU output off)."""
    out = tempfile.mkdtemp()
    cmd = [os.path.join(build, "dualcontact"), "--output", out,
           "--set", "Output/Write VTU=false"]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    cmd.append(os.path.join(TOP, "prm", scene))
    if ranks > 1:
        cmd = mpirun(ranks) + cmd
    # A study's run may take minutes: the run's description (its size), its
    # progress lines and the line that ends the iteration go on to the
    # screen, indented under the study's own lines.
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True) as child:
        for line in child.stdout:
            text = line.strip()
            if text.startswith(("iteration ", "converged after", "NOT converged", "nested start")) or " iteration, " in text:
                print("    " + text, flush=True)
    if child.returncode != 0:
        raise subprocess.CalledProcessError(child.returncode, cmd)
    summary = summary_file.load(os.path.join(out, "summary.json"))
    if not profile:
        return summary
    with open(os.path.join(out, "profile_final.csv")) as f:
        return summary, list(csv.DictReader(f))


def richardson_limit(forces):
    """The limit of the last three of @p forces (levels halving h) and the
    observed order: F3 + (F3 - F2) / (2^p - 1), with p = log2 of the ratio of
    the changes; first order where they do not yet fall monotonically."""
    f1, f2, f3 = forces[-3:]
    ratio = (f2 - f1) / (f3 - f2) if f3 != f2 else math.inf
    order = math.log2(ratio) if 1 < ratio < math.inf else 1.0
    return f3 + (f3 - f2) / (2 ** order - 1), order
