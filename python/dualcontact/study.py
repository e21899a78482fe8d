"""What the benchmarks share: a run whose progress shows under the
study's own lines, and the one Richardson extrapolation they use."""
import math
import os

from .runner import run as run_program


def _show(line):
    """A study's run may take minutes: its description, its progress lines
    and the line that ends the iteration go on to the screen, indented."""
    text = line.strip()
    if text.startswith(("iteration ", "converged after", "NOT converged", "nested start")) or " iteration, " in text:
        print("    " + text, flush=True)


def run(build, scene, settings, ranks=1, profile=False):
    """Run the scene file @p scene of the build directory @p build's program
    with the {entry: value} overrides (VTU output off); the flat summary,
    and with @p profile also the final profile's rows."""
    os.environ["DUALCONTACT"] = os.path.join(build, "dualcontact")
    result = run_program(scene, dict({"Output/Write VTU": False}, **settings), ranks=ranks, on_line=_show)
    if not profile:
        return result.summary
    return result.summary, result.table("profile_final.csv")


def richardson_limit(forces):
    """The limit of the last three of @p forces (levels halving h) and the
    observed order: F3 + (F3 - F2) / (2^p - 1), with p = log2 of the ratio of
    the changes; first order where they do not yet fall monotonically."""
    f1, f2, f3 = forces[-3:]
    ratio = (f2 - f1) / (f3 - f2) if f3 != f2 else math.inf
    order = math.log2(ratio) if 1 < ratio < math.inf else 1.0
    return f3 + (f3 - f2) / (2 ** order - 1), order
