#!/usr/bin/python3
"""The pinned-answer check fails on a moved answer:

  check_answer_drift.py CASE OUTPUT KEY...

OUTPUT is a run of CASE's scene with one input moved by 1e-6 relative;
`answers.py check CASE --output OUTPUT` must fail, naming each KEY.
"""
import os
import subprocess
import sys

case, output, keys = sys.argv[1], sys.argv[2], sys.argv[3:]
answers = os.path.join(os.path.dirname(os.path.abspath(__file__)), "answers.py")
run = subprocess.run([sys.executable, answers, "check", case, "--output", output],
                     capture_output=True, text=True)
print(run.stdout)
failed = [line.split(":")[0].strip() for line in run.stdout.splitlines() if line.endswith("FAILED")]
missing = [key for key in keys if key not in failed]
if run.returncode == 0 or missing:
    sys.exit(f"FAILED: the check of a moved answer did not fail on {missing or keys}")
print(f"the moved answer fails the pinned check on {', '.join(failed)}")
