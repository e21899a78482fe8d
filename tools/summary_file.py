"""Read a summary.json (doc/summary.md) as one flat dict.

The reader is the Python package's (python/dualcontact/results.py); the
tools and checks that import it by this name get it from there:
load(path)["total_force"], flatten(nested), warning_messages(summary).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "python"))
from dualcontact.results import flatten, warning_messages  # noqa: E402,F401
from dualcontact.results import load_summary as load  # noqa: E402,F401
