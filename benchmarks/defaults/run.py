#!/usr/bin/python3
"""Every scene of prm/ with today's default scheme against the scheme it ran
before `Solver/Scheme = automatic` (the one its file named at 5fd7594, else
the paper's first-order step, the old default), side by side in one run.

  PYTHONPATH=python benchmarks/defaults/run.py [BUILD_DIR] [--repeats N]

Times the whole process with the scene's default outputs (the best of N),
prints the table as it goes, and writes it to benchmarks/defaults/README.md.
"""
import argparse
import os
import platform
import subprocess
import tempfile
import time

import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
BEFORE = "5fd7594"


def scheme_before(scene):
    """The scheme the scene's file named at BEFORE, else first order."""
    shown = subprocess.run(["git", "-C", TOP, "show", f"{BEFORE}:prm/{scene}"], capture_output=True, text=True)
    for line in shown.stdout.splitlines():
        words = line.split("#")[0].split("=")
        if len(words) == 2 and words[0].split() == ["set", "Scheme"]:
            return words[1].strip()
    return "first order"


def timed(scene, settings, repeats):
    best, result = None, None
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as out:
            start = time.monotonic()
            run = dualcontact.run(os.path.join(TOP, "prm", scene), settings, output=out, check=False)
            seconds = time.monotonic() - start
            summary = run.summary if os.path.exists(run.file("summary.json")) else {}
            if best is None or seconds < best:
                best, result = seconds, (run.status, summary.get("scheme", "?"), summary.get("iterations", "?"),
                                         summary.get("total_force"))
    return best, result


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    os.environ["DUALCONTACT"] = os.path.join(args.build, "dualcontact")
    scenes = sorted(f for f in os.listdir(os.path.join(TOP, "prm")) if f.endswith(".prm"))
    header = ["| scene | scheme now | iterations | whole run [s] | scheme before | iterations | whole run [s] | force moved |",
              "|---|---|---|---|---|---|---|---|"]
    print("\n".join(header), flush=True)
    rows, total_now, total_before = [], 0., 0.
    for scene in scenes:
        now_s, (now_status, now_scheme, now_its, now_force) = timed(scene, {}, args.repeats)
        old = scheme_before(scene)
        old_s, (old_status, _, old_its, old_force) = timed(scene, {"Solver/Scheme": old}, args.repeats)
        moved = (abs(now_force - old_force) / abs(old_force)
                 if isinstance(now_force, float) and isinstance(old_force, float) and old_force else float("nan"))
        mark = lambda status: "" if status == 0 else f" (exit {status})"
        rows.append(f"| {scene[:-4]} | {now_scheme}{mark(now_status)} | {now_its} | {now_s:.2f} | "
                    f"{old}{mark(old_status)} | {old_its} | {old_s:.2f} | {moved:.1e} |")
        total_now += now_s
        total_before += old_s
        print(rows[-1], flush=True)
    rows.append(f"| **all {len(scenes)}** | | | **{total_now:.1f}** | | | **{total_before:.1f}** | |")
    print(rows[-1])
    print(f"today's defaults take {total_now / total_before:.2f} of the time the old ones took")
    text = ["# Fast by default: every scene, today's scheme against the old default", "",
            f"Made by `PYTHONPATH=python benchmarks/defaults/run.py --repeats {args.repeats}` on "
            f"{platform.node()} ({os.cpu_count()} cores, one rank), both columns in the same run, "
            "scene by scene in turn. Whole processes with each scene's default outputs, the best of "
            f"{args.repeats}. 'Before' runs today's program with `Solver/Scheme` set to what the scene ran "
            f"before `automatic` existed: the scheme its file named at {BEFORE}, else the paper's first-order "
            "step (the old default). 'Force moved': the total force's relative difference between the two "
            "(both within their own stopping tolerance).", ""] + header + rows + [
            "", f"Today's defaults take {total_now / total_before:.2f} of the old defaults' time "
            f"({total_now:.1f} s against {total_before:.1f} s).", ""]
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(text))
    print("wrote benchmarks/defaults/README.md")


main()
