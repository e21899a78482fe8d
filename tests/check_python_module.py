#!/usr/bin/python3
"""The Python module (python/dualcontact, `import dualcontact`) against the
program it drives:

  check_python_module.py SCENE WORK

- run() with overrides gives the summary the program wrote (the depth set,
  a converged answer), and the history a row per iteration;
- sweep() gives a row per value, its last the run's summary;
- a refused scene raises RunError with the exit status 2 and the message,
  and check=False returns it instead;
- read_table() gives numbers as floats and an empty cell as None;
- scene_entries() reads a scene file's entries by their full names.
"""
import os
import shutil
import sys

import dualcontact

scene, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def expect(ok, message):
    print(("ok      " if ok else "FAILED  ") + message)
    if not ok:
        failures.append(message)


quick = {"Output/Write VTU": False, "Solver/Scheme": "active set"}
single = dualcontact.run(scene, dict(quick, **{"Loading/Depth": 0.1}), output=os.path.join(work, "single"))
summary = single.summary
expect(single.status == 0 and single.converged, "run(): converged, exit status 0")
expect(summary["depth"] == 0.1, f"run(): the override reached the program (depth {summary['depth']})")
expect(len(single.history) == summary["iterations"] + 1 and single.history[-1]["depth"] == 0.1,
       f"history: {len(single.history)} rows for iterations 0 ... {summary['iterations']}")
curve = dualcontact.sweep(scene, "depth", [0.05, 0.1], quick, output=os.path.join(work, "sweep"))
rows = curve.sweep
expect([r["depth"] for r in rows] == [0.05, 0.1], f"sweep(): a row per depth {[r['depth'] for r in rows]}")
expect(abs(rows[-1]["total_force"] / summary["total_force"] - 1) < 1e-6,
       f"sweep(): the last point is the single run's answer ({rows[-1]['total_force']} against "
       f"{summary['total_force']})")
expect(single.sweep == [], "a run that swept nothing has no sweep rows")
try:
    dualcontact.run(scene, {"Loading/Depth": "deep"}, output=os.path.join(work, "refused"))
    expect(False, "a refused scene raises RunError")
except dualcontact.RunError as error:
    expect(error.result.status == 2 and "Loading/Depth" in str(error),
           f"a refused scene raises RunError, status {error.result.status}: {str(error)[:80]}")
kept = dualcontact.run(scene, {"Loading/Depth": "deep"}, output=os.path.join(work, "unchecked"), check=False)
expect(kept.status == 2 and not kept.converged, "check=False returns the refused run, its summary says so")
table = os.path.join(work, "table.csv")
with open(table, "w") as f:
    f.write("a,b,c\n1.5,,x\n")
expect(dualcontact.read_table(table) == [{"a": 1.5, "b": None, "c": "x"}], "read_table(): floats, None, text")
scene_file = os.path.join(work, "entries.prm")
with open(scene_file, "w") as f:
    f.write("# a comment\nsubsection Body\n  subsection Half-space\n    set Grid cells per side = 32 # M\n"
            "  end\n  set Model = half-space\nend\nset Top = 1\n")
expect(dualcontact.scene_entries(scene_file) ==
       {"Body/Half-space/Grid cells per side": "32", "Body/Model": "half-space", "Top": "1"},
       "scene_entries(): full names, values as written, comments dropped")
print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
