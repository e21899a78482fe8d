"""Running dualcontact from the tools: one scene, --set overrides, a fresh
output directory; returns the summary (and the final profile)."""
import csv
import json
import os
import subprocess
import tempfile
import summary_file  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(build, scene, settings, ranks=1, profile=False):
    """Run prm/SCENE with the {entry: value} overrides (VTU output off)."""
    out = tempfile.mkdtemp()
    cmd = [os.path.join(build, "dualcontact"), "--output", out,
           "--set", "Output/Write VTU=false"]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    cmd.append(os.path.join(TOP, "prm", scene))
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    summary = summary_file.load(os.path.join(out, "summary.json"))
    if not profile:
        return summary
    with open(os.path.join(out, "profile_final.csv")) as f:
        return summary, list(csv.DictReader(f))
