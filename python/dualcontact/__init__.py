"""dualcontact from Python: run a scene with overrides, read what it wrote,
and sweep a load.

    import dualcontact

    result = dualcontact.run("prm/ball_halfspace.prm", {"Loading/Depth": 0.1})
    result.summary["total_force"]        # summary.json, as one flat dict
    result.history[-1]["max_change"]     # history.csv, a dict per row

    curve = dualcontact.sweep("prm/ball_block.prm", "depth", [0.02, 0.035, 0.05])
    [row["total_force"] for row in curve.sweep]   # sweep.csv, a dict per point

The program is found as $DUALCONTACT, else next to this package when both
were installed together (cmake --install), else on PATH.
"""
from .results import Result, load_summary, read_table, scene_entries, warning_messages
from .runner import RunError, executable, run, sweep

__all__ = ["Result", "RunError", "executable", "load_summary", "read_table", "run", "scene_entries",
           "sweep", "warning_messages"]
