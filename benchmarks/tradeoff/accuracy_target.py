#!/usr/bin/python3
"""The cheapest settings for a requested accuracy of the force (doc/accuracy.md).

  accuracy_target.py SCENE --target 0.001 [--build DIR] [--set ENTRY=VALUE ...]
                     [--quantity total_force] [--max-level N] [--json FILE]
                     [--verify closed-form | --verify finer]

The recipe, drawn from benchmarks/tradeoff/README.md:
  1. the scheme: conjugate gradients (Anderson with a friction law, which
     conjugate gradients cannot take);
  2. the stopping rule: relative, tolerance = target / 10 with conjugate
     gradients, target / 100 with Anderson: the study's worst stopping
     error was 0.78 times the tolerance for the first, 6 times for the
     second, so either leaves at most 8 % of the target to stopping;
  3. the grid or mesh: refined level by level (the half-space's cells per
     side doubled from 8; the FEM's global refinements from 1, the scene's
     local refinements kept) until the discretisation error, estimated from
     the last three or four levels, is below the target. With the changes
     d_L = F_L - F_{L-1} and their ratio per level r = |d_L / d_{L-2}|^(1/2)
     (|d_L / d_{L-1}| on the third level; clipped to [0.5, 0.9]: never
     assumed faster than first order, since the forces
     of contact problems converge irregularly as cells enter and leave the
     contact; no slower than a ratio of 0.9), the error left at level L is
     taken as |d_L| r / (1 - r), the tail of a geometric series, and must
     be below half the target - but only once two changes in a row have
     the same sign: before, the levels are not yet approaching the limit
     (the flat punch's force falls from M = 8 to 16 and rises after), and
     the estimate would be a guess. Changes both below a hundredth of the
     target count as settled.
The answer is level L's run, with its settings, force and estimated error.

--verify closed-form: exit 1 unless the answer is within the target of the
scene's closed-form force (summary.json's closed_form_total_force).
--verify finer: exit 1 unless it is within the target of a reference found
by going on two levels more and extrapolating (Richardson, observed order).
"""
import argparse
import json
import math
import os
import sys
import time

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")


def parse_prm(path):
    """The scene's entries as {'Section/Entry': value}, enough to tell the engine and law."""
    entries, sections = {}, []
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].strip()
            if words.startswith("subsection "):
                sections.append(words[len("subsection "):].strip())
            elif words == "end":
                sections.pop()
            elif words.startswith("set ") and "=" in words:
                key, value = words[4:].split("=", 1)
                entries["/".join(sections + [key.strip()])] = value.strip()
    return entries


def level_settings(fem, level):
    if fem:
        return {"Body/Finite element/Global refinements": level}
    return {"Body/Half-space/Grid cells per side": 8 * 2 ** level}


def error_estimate(values, target):
    """The discretisation error left in the last of @p values (levels halving h), relative."""
    if len(values) < 3:
        return math.inf
    d, d_before = values[-1] - values[-2], values[-2] - values[-3]
    scale = abs(values[-1])
    if max(abs(d), abs(d_before)) <= 1e-2 * target * scale:
        return max(abs(d), abs(d_before)) / scale  # settled below what the target can see
    if d * d_before <= 0:
        return math.inf  # not yet approaching the limit from one side: pre-asymptotic
    # The ratio over two steps where there are four levels: one change can
    # be small by chance (two levels' forces agreeing where cells entered
    # and left the contact), and the ratio to it would mean nothing.
    if len(values) >= 4 and values[-3] != values[-4]:
        r = math.sqrt(abs(d) / abs(values[-3] - values[-4]))
    else:
        r = abs(d) / abs(d_before)
    r = min(max(r, 0.5), 0.9)
    return abs(d) * r / (1 - r) / scale


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("--target", type=float, required=True, help="relative error of the force")
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--set", action="append", default=[], metavar="ENTRY=VALUE")
    parser.add_argument("--quantity", default="total_force", help="summary.json key to converge")
    parser.add_argument("--max-level", type=int, default=None,
                        help="finest level tried (default: M = 1024, or 6 global refinements)")
    parser.add_argument("--json", help="write the choice and every level's run here")
    parser.add_argument("--verify", choices=("closed-form", "finer"))
    args = parser.parse_args()

    scene = os.path.abspath(args.scene)
    entries = parse_prm(scene)
    overrides = dict(s.split("=", 1) for s in args.set)
    entries.update(overrides)
    fem = entries.get("Body/Model", "half-space") != "half-space"
    friction = entries.get("Contact/Law", "frictionless") != "frictionless"
    max_level = args.max_level if args.max_level is not None else (6 if fem else 7)
    tolerance = args.target / (100 if friction else 10)
    base = dict(overrides, **{"Solver/Scheme": "anderson" if friction else "conjugate gradient",
                              "Solver/Tolerance": f"{tolerance:g}",
                              "Solver/Tolerance meaning": "relative",
                              "Solver/Maximum iterations": 100000})
    print(f"{os.path.basename(scene)}: target {args.target:g} on {args.quantity}; "
          f"{base['Solver/Scheme']}, relative tolerance {tolerance:g}", flush=True)

    runs, values, chosen = [], [], None
    level = 1 if fem else 0
    while level <= max_level + (2 if args.verify == "finer" and chosen else 0):
        settings = dict(base, **level_settings(fem, level))
        start = time.time()
        s = study.run(args.build, os.path.join(PRM, scene), settings)
        values.append(s[args.quantity])
        estimate = error_estimate(values, args.target)
        runs.append({"settings": level_settings(fem, level), "value": values[-1],
                     "estimated_error": estimate, "seconds": time.time() - start,
                     "summary": {k: s.get(k) for k in ("closed_form_total_force", "iterations",
                                                        "contact_points", "dofs")}})
        print(f"  {list(level_settings(fem, level).items())[0]}: {args.quantity} = {values[-1]:.10g}, "
              f"estimated error {estimate:.2e}, {runs[-1]['seconds']:.3g} s", flush=True)
        if chosen is None and estimate <= args.target / 2:
            chosen = len(runs) - 1
            if args.verify != "finer":
                break
        if chosen is not None and len(runs) == chosen + 3:
            break
        level += 1

    if chosen is None:
        print(f"not reached by level {max_level}: the finest run's estimated error is "
              f"{runs[-1]['estimated_error']:.2e}")
        sys.exit(3)
    answer = runs[chosen]
    used = dict(base, **answer["settings"])
    print(f"use: " + " ".join(f'--set "{k}={v}"' for k, v in used.items()))
    print(f"{args.quantity} = {answer['value']:.10g}, estimated error "
          f"{answer['estimated_error']:.2e} <= {args.target:g}")
    result = {"target": args.target, "settings": used, "value": answer["value"],
              "estimated_error": answer["estimated_error"], "runs": runs}

    status = 0
    if args.verify:
        if args.verify == "closed-form":
            reference = answer["summary"]["closed_form_total_force"]
        else:
            reference, _ = study.richardson_limit([r["value"] for r in runs[chosen:chosen + 3]])
        error = abs(answer["value"] / reference - 1)
        result.update(reference=reference, error=error)
        print(f"verified against {args.verify} {reference:.10g}: error {error:.2e} "
              f"{'<=' if error <= args.target else '>'} target {args.target:g}")
        status = 0 if error <= args.target else 1
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    sys.exit(status)


if __name__ == "__main__":
    main()
