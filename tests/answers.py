#!/usr/bin/python3
"""Pinned answers: the key results of a scene or a test case, kept in
tests/answers/<group>/<case>.json and compared with every run.

  answers.py check GROUP/CASE --output DIR
      compare DIR/summary.json (the run of ctest's GROUP/CASE) with the
      reference tests/answers/GROUP/CASE.json; ctest runs this as
      answer/GROUP/CASE after the case itself.
  answers.py pin [--build DIR] [GROUP/CASE ...]
      run the cases through ctest and write their references anew (all
      pinned cases when none is named; a case not yet pinned is added).
      `make pin-answers` runs it for all. Regenerate on purpose only, and
      say in the commit why the answers moved.

What is pinned: every value of summary.json's "solution" section (force,
peak and centre pressure, contact, stick and slip areas, tangential forces,
creepages) to the reference's relative tolerance, and the iteration count
within a band; for a sweep, the same values of every point in sweep.csv
(as "point_3.total_force"). A value near zero is compared against the largest pinned
value of its own unit, so that round-off in a value that is zero by symmetry
does not count.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
import dualcontact

DEFAULT_TOLERANCE = 1e-7
# A value is measured against max(|reference|, this fraction of the largest
# reference value of its unit).
UNIT_FLOOR = 1e-3


def reference_path(case):
    return os.path.join(HERE, "answers", case + ".json")


def iteration_band(iterations):
    """Counts may move a little with round-off near a stopping threshold."""
    return max(2, math.ceil(0.1 * iterations))


def floors(answer, units):
    largest = {}
    for key, value in answer.items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            unit = units.get(key, key)
            largest[unit] = max(largest.get(unit, 0.0), abs(value))
    return {key: UNIT_FLOOR * largest[units.get(key, key)] for key in answer
            if units.get(key, key) in largest}


def compare(summary, reference):
    """Lines describing each comparison, and the keys that failed."""
    lines, failed = [], []
    tolerance = reference["tolerance"]
    answer, units = reference["answer"], reference.get("units", {})
    floor = floors(answer, units)
    for key, expected in answer.items():
        if key not in summary:
            lines.append(f"{key}: missing from the summary  FAILED")
            failed.append(key)
            continue
        value = summary[key]
        if isinstance(expected, bool) or not isinstance(expected, (int, float)):
            ok = value == expected
            lines.append(f"{key}: {value} against {expected}" + ("" if ok else "  FAILED"))
        else:
            scale = max(abs(expected), floor.get(key, 0.0))
            difference = abs(value - expected)
            ok = difference <= tolerance * scale
            relative = difference / scale if scale > 0 else difference
            lines.append(f"{key}: {value:.10g} against {expected:.10g}, {relative:.2g} "
                         f"of its scale (allowed {tolerance:.2g})" + ("" if ok else "  FAILED"))
        if not ok:
            failed.append(key)
    expected_iterations = reference["iterations"]
    band = iteration_band(expected_iterations)
    ok = abs(summary["iterations"] - expected_iterations) <= band
    lines.append(f"iterations: {summary['iterations']} against {expected_iterations} "
                 f"(allowed +-{band})" + ("" if ok else "  FAILED"))
    if not ok:
        failed.append("iterations")
    return lines, failed


def sweep_answers(output, solution_keys):
    """Each sweep point's values of the solution section, as point_<n>.<key>."""
    path = os.path.join(output, "sweep.csv")
    if not os.path.exists(path):
        return {}
    values = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            for key in solution_keys:
                if row.get(key, "") != "":
                    values[f"point_{row['point']}.{key}"] = float(row[key])
    return values


def unit_key(key):
    """The summary key a pinned key stands for: point_3.total_force is a total_force."""
    return key.split(".", 1)[1] if key.startswith("point_") else key


def check(case, output):
    path = reference_path(case)
    if not os.path.exists(path):
        print(f"FAILED: {case} has no pinned answer ({os.path.relpath(path, TOP)}); "
              f"write it with `tests/answers.py pin {case}`")
        return 1
    with open(path) as f:
        reference = json.load(f)
    summary = dualcontact.load_summary(os.path.join(output, "summary.json"))
    summary.update(sweep_answers(output, {unit_key(k) for k in reference["answer"]}))
    lines, failed = compare(summary, reference)
    print(f"{case}: the run in {output} against {os.path.relpath(path, TOP)}")
    for line in lines:
        print("  " + line)
    if failed:
        print(f"FAILED: {', '.join(failed)} moved. If the change is intended, regenerate "
              f"the reference with `tests/answers.py pin {case}` (or `make pin-answers`) "
              f"and say in the commit why the answer moved.")
        return 1
    print("all pinned values hold")
    return 0


def pinned_cases():
    root = os.path.join(HERE, "answers")
    cases = []
    for group in sorted(os.listdir(root)):
        for name in sorted(os.listdir(os.path.join(root, group))):
            if name.endswith(".json"):
                cases.append(f"{group}/{name[:-5]}")
    return cases


def write_reference(case, output):
    with open(os.path.join(output, "summary.json")) as f:
        nested = json.load(f)
    full, solution = dualcontact.results.flatten(nested), nested["solution"]
    path = reference_path(case)
    tolerance = DEFAULT_TOLERANCE
    if os.path.exists(path):  # a case's own tolerance survives regeneration
        with open(path) as f:
            tolerance = json.load(f)["tolerance"]
    answer = dict(solution)
    answer.update(sweep_answers(output, [k for k, v in solution.items() if not isinstance(v, bool)]))
    units = {key: full["units"][unit_key(key)] for key in answer
             if unit_key(key) in full.get("units", {})}
    reference = {"case": case, "tolerance": tolerance, "iterations": full["iterations"],
                 "answer": answer, "units": units}
    os.makedirs(os.path.dirname(path), exist_ok=True)
    temporary = path + ".new"
    with open(temporary, "w") as f:
        json.dump(reference, f, indent=1)
        f.write("\n")
    os.replace(temporary, path)
    print(f"pinned {case}: force {solution.get('total_force')}, {full['iterations']} iterations")


def pin(build, cases):
    cases = cases or pinned_cases()
    pattern = "^(" + "|".join(cases) + ")$"
    status = subprocess.call(["ctest", "--test-dir", build, "-j", "2", "-R", pattern, "--output-on-failure"])
    if status != 0:
        print("some cases failed to run; no reference written", file=sys.stderr)
        return status
    for case in cases:
        write_reference(case, os.path.join(build, "tests", "output", case))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    checking = commands.add_parser("check")
    checking.add_argument("case")
    checking.add_argument("--output", required=True)
    pinning = commands.add_parser("pin")
    pinning.add_argument("cases", nargs="*")
    pinning.add_argument("--build", default=os.path.join(TOP, "build"))
    args = parser.parse_args()
    if args.command == "check":
        return check(args.case, args.output)
    return pin(args.build, args.cases)


if __name__ == "__main__":
    sys.exit(main())
