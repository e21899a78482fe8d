#!/usr/bin/python3
"""Run dualcontact (argv[1]) with --output argv[2] and the remaining
arguments, and check that the error line is on stderr only and the results
on stdout."""
import subprocess
import sys

binary, output, rest = sys.argv[1], sys.argv[2], sys.argv[3:]
run = subprocess.run([binary, "--output", output] + rest, capture_output=True, text=True)
bad = []
if "dualcontact: error:" not in run.stderr:
    bad.append("no error line on stderr")
if "dualcontact: error:" in run.stdout:
    bad.append("the error line is on stdout")
if "total force" not in run.stdout:
    bad.append("the results are not on stdout")
print("\n".join(bad) if bad else "errors on stderr, results on stdout")
sys.exit(1 if bad else 0)
