"""Running dualcontact from the tools, through the Python package
(python/dualcontact): one scene of prm/, --set overrides, a fresh output
directory; returns the summary (and the final profile). Also the tools'
one Richardson extrapolation."""
import csv
import math
import os

import summary_file  # noqa: F401 (puts the Python package on the path)
import dualcontact

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
mpirun = dualcontact.runner.mpirun


def _show(line):
    """A study's run may take minutes: the run's description (its size), its
    progress lines and the line that ends the iteration go on to the
    screen, indented under the study's own lines."""
    text = line.strip()
    if text.startswith(("iteration ", "converged after", "NOT converged", "nested start")) or " iteration, " in text:
        print("    " + text, flush=True)


def run(build, scene, settings, ranks=1, profile=False):
    """Run prm/SCENE with the {entry: value} overrides (VTU output off) by
    the Python package; the summary (and the final profile's rows)."""
    os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
    result = dualcontact.run(os.path.join(TOP, "prm", scene), dict({"Output/Write VTU": False}, **settings),
                             ranks=ranks, on_line=_show)
    summary = result.summary
    if not profile:
        return summary
    with open(result.file("profile_final.csv")) as f:
        return summary, list(csv.DictReader(f))


def richardson_limit(forces):
    """The limit of the last three of @p forces (levels halving h) and the
    observed order: F3 + (F3 - F2) / (2^p - 1), with p = log2 of the ratio of
    the changes; first order where they do not yet fall monotonically."""
    f1, f2, f3 = forces[-3:]
    ratio = (f2 - f1) / (f3 - f2) if f3 != f2 else math.inf
    order = math.log2(ratio) if 1 < ratio < math.inf else 1.0
    return f3 + (f3 - f2) / (2 ** order - 1), order
