"""Read a summary.json (doc/summary.md) as one flat dict.

summary.json nests its keys by section (run, mesh, solver, solution,
reference, timings); every key is unique over all sections, so scripts
address a value by its key alone: load(path)["total_force"]. "warnings"
stays the list of {"code", "message"} objects. A flat summary (older runs
kept in a cache) is returned as it is.
"""
import json


def flatten(summary):
    flat = {}
    for name, value in summary.items():
        if name == "units":  # {key: unit}, kept as it is
            flat[name] = value
        elif isinstance(value, dict):
            for key, leaf in value.items():
                if key in flat:
                    raise ValueError(f"summary key {key!r} appears in two sections")
                flat[key] = leaf
        else:
            flat[name] = value
    return flat


def load(path):
    with open(path) as f:
        return flatten(json.load(f))


def warning_messages(summary):
    """The warnings' messages (also of a flat summary whose warnings are strings)."""
    return [w["message"] if isinstance(w, dict) else w for w in summary.get("warnings", [])]
