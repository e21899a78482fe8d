#!/usr/bin/python3
"""A sweep in one run against the same points run one by one.

  benchmarks/sweep/run.py [--build DIR] [--repeat N]

For each sweep scene in prm/ (hertz_load_curve, kalker_creep_curve), times
the whole process as the user waits for it, with the default outputs:
  - the sweep: one run, all points, each from the last one's answer;
  - the points alone: one run per value (Loading/Sweep/Quantity = none and
    the value set; 'free' as Loading/Rolling/Mode = free), one after another.
Best of N repeats of each (the machine is noisy), side by side in one run.
Prints the table and writes it into benchmarks/sweep/README.md between its
markers.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
import dualcontact
SCENES = ["hertz_load_curve", "kalker_creep_curve"]
ENTRY = {"force": "Loading/Force", "depth": "Loading/Depth",
         "longitudinal creepage": "Loading/Rolling/Longitudinal creepage",
         "lateral creepage": "Loading/Rolling/Lateral creepage",
         "spin creepage": "Loading/Rolling/Spin creepage"}


def sweep_of(scene):
    text = open(scene).read()
    quantity = re.search(r"set\s+Quantity\s*=\s*([^#\n]*)", text).group(1).strip()
    values = [v.strip() for v in re.search(r"set\s+Values\s*=\s*([^#\n]*)", text).group(1).split(",")]
    return quantity, values


def timed(command):
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - started


def iterations(directory):
    return int(dualcontact.load_summary(directory)["iterations"])


def one_by_one(dc, scene, quantity, values, out):
    total, its = 0.0, 0
    for k, value in enumerate(values):
        directory = os.path.join(out, f"point_{k + 1}")
        shutil.rmtree(directory, ignore_errors=True)
        settings = ["Loading/Sweep/Quantity=none", "Loading/Sweep/Values="]
        if value == "free":
            settings.append("Loading/Rolling/Mode=free")
        else:
            settings.append(f"{ENTRY[quantity]}={value}")
        command = [dc, scene, "--output", directory]
        for s in settings:
            command += ["--set", s]
        total += timed(command)
        its += iterations(directory)
    return total, its


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    dc = os.path.join(args.build, "dualcontact")
    out = "/tmp/dualcontact_sweep_benchmark"
    rows = []
    for name in SCENES:
        scene = os.path.join(TOP, "prm", name + ".prm")
        quantity, values = sweep_of(scene)
        print(f"{name}: {len(values)} points of {quantity} ...", flush=True)
        sweep_times, alone_times = [], []
        for r in range(args.repeat):
            directory = os.path.join(out, name, "sweep")
            shutil.rmtree(directory, ignore_errors=True)
            sweep_times.append(timed([dc, scene, "--output", directory]))
            sweep_iterations = iterations(directory)
            alone, alone_iterations = one_by_one(dc, scene, quantity, values, os.path.join(out, name))
            alone_times.append(alone)
            print(f"  repeat {r + 1}: sweep {sweep_times[-1]:.2f} s, one by one {alone:.2f} s", flush=True)
        rows.append((name, len(values), min(sweep_times), sweep_iterations, min(alone_times), alone_iterations))
    table = ["| scene | points | one sweep [s] | its iterations | points one by one [s] | their iterations | ratio |",
             "|---|---|---|---|---|---|---|"]
    for name, n, ts, its, ta, ita in rows:
        table.append(f"| {name} | {n} | {ts:.2f} | {its} | {ta:.2f} | {ita} | {ta / ts:.1f}x |")
    text = "\n".join(table)
    print(text)
    readme = os.path.join(HERE, "README.md")
    body = open(readme).read()
    begin, end = "<!-- table begin -->", "<!-- table end -->"
    stamp = time.strftime("%Y-%m-%d")
    new = f"{begin}\nMeasured {stamp} on this project's 2-core machine, best of {args.repeat}:\n\n{text}\n{end}"
    body = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda m: new, body, flags=re.S)
    with open(readme, "w") as f:
        f.write(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
