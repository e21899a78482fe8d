#!/usr/bin/python3
"""Run every scene in prm/ (and a few variants that reach both algorithms,
both conditions, force control and both schemes) and keep their summaries;
or compare two such sets.

A change that should not change answers is checked with it:

    tools/compare_scenes.py run  build before/     # on the old code
    tools/compare_scenes.py run  build after/      # on the new code
    tools/compare_scenes.py diff before/ after/    # exit 1 if any answer moved

The comparison asks total force, maximum pressure, centre pressure and
contact area to agree to --tolerance (relative, default 1e-4) and says
where the iteration count or the convergence flag differ."""
import argparse
import glob
import os
import sys
import dualcontact

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEYS = ["total_force", "max_pressure", "centre_pressure", "contact_area"]
# Compared too where a run has them (friction, rolling).
OPTIONAL_KEYS = ["tangential_force_x", "tangential_force_y", "stick_area",
                 "longitudinal_creepage"]

# name: (scene, {entry: value})
VARIANTS = {
    "ball_halfspace_dual": ("ball_halfspace.prm", {"Contact/Algorithm": "dual"}),
    "ball_halfspace_accelerated": ("ball_halfspace.prm", {"Solver/Scheme": "accelerated"}),
    "ball_halfspace_force": ("ball_halfspace.prm", {"Loading/Mode": "force",
                                                    "Loading/Force": "0.2"}),
    "ball_halfspace_linearized_dual": ("ball_halfspace_linearized.prm",
                                       {"Contact/Algorithm": "dual"}),
    "ball_block_primal": ("ball_block.prm", {"Contact/Algorithm": "primal"}),
    "ball_block_accelerated": ("ball_block.prm", {"Solver/Scheme": "accelerated"}),
    "ball_block_active_set_primal": ("ball_block.prm", {"Solver/Scheme": "active set",
                                                        "Contact/Algorithm": "primal"}),
    "ball_halfspace_active_set": ("ball_halfspace.prm", {"Solver/Scheme": "active set"}),
    "rolling_paper_march": ("rolling_paper.prm", {"Loading/Rolling/Method": "march",
                                                  "Solver/Scheme": "accelerated"}),
    "rolling_paper_free": ("rolling_paper.prm", {"Loading/Rolling/Mode": "free"}),
}


def runs():
    for scene in sorted(glob.glob(os.path.join(TOP, "prm", "*.prm"))):
        yield os.path.basename(scene)[:-4], (os.path.basename(scene), {})
    yield from VARIANTS.items()


def run_all(build, directory):
    os.makedirs(directory, exist_ok=True)
    for name, (scene, settings) in runs():
        out = os.path.join(directory, name)
        print(f"{name:36s}", end=" ", flush=True)
        os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
        result = dualcontact.run(os.path.join(TOP, "prm", scene), dict({"Output/Write VTU": False}, **settings),
                                 output=out, check=False)
        print(f"exit {result.status}", flush=True)


def relative(a, b, floor=1e-300):
    """|a - b| against the larger of the two, or against floor where both are
    round-off (a tangential force that is zero by symmetry)."""
    return abs(a - b) / max(abs(a), abs(b), floor)


def compare(first, second, tolerance):
    bad = 0
    for name, _ in runs():
        paths = [os.path.join(d, name, "summary.json") for d in (first, second)]
        if not all(os.path.exists(p) for p in paths):
            print(f"{name:36s} missing summary")
            bad += 1
            continue
        a, b = (dualcontact.load_summary(p) for p in paths)
        refused = [d for d, s in zip((first, second), (a, b)) if "total_force" not in s]
        if refused:
            # A scene one of the two builds does not know (new entries): nothing to compare.
            print(f"{name:36s} refused in {', '.join(refused)}: {(a if 'total_force' not in a else b).get('error', '')}")
            bad += len(refused) == 2
            continue
        keys = KEYS + [k for k in OPTIONAL_KEYS if k in a and k in b]
        floor = 1e-9 * abs(a["total_force"])
        moved = [f"{k} {a[k]:.10g} -> {b[k]:.10g}" for k in keys
                 if relative(a[k], b[k], floor) > tolerance]
        notes = []
        if a["converged"] != b["converged"]:
            moved.append(f"converged {a['converged']} -> {b['converged']}")
        if a["iterations"] != b["iterations"]:
            notes.append(f"iterations {a['iterations']} -> {b['iterations']}")
        worst = max(relative(a[k], b[k], floor) for k in keys)
        print(f"{name:36s} {'MOVED' if moved else 'same '} (largest change {worst:.1e})"
              + "".join("; " + m for m in moved + notes))
        bad += bool(moved)
    return bad


parser = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
sub = parser.add_subparsers(dest="command", required=True)
r = sub.add_parser("run")
r.add_argument("build")
r.add_argument("directory")
d = sub.add_parser("diff")
d.add_argument("first")
d.add_argument("second")
d.add_argument("--tolerance", type=float, default=1e-4)
args = parser.parse_args()
if args.command == "run":
    run_all(args.build, args.directory)
else:
    sys.exit(1 if compare(args.first, args.second, args.tolerance) else 0)
