#!/usr/bin/python3
"""Faults that need a set-up of their own (tests/cli/fault_*.prm).

  check_fault_battery.py CHECK DUALCONTACT TOP OUT

CHECK is one of:
  mesh-version     a .msh whose version line reads 5.0: refused (exit 2, the
                   line named) under a 4 GB address-space limit, not a 24 GB
                   allocation;
  mesh-nan         a NaN node coordinate: refused naming the coordinate;
  mesh-scaled      the mesh scaled by 1e-12 under the scene's depth: refused
                   naming Loading/Depth and the body's extent, before the
                   body is built (it ended as "diverged, try a smaller step");
  self-include     a prm file that includes itself: refused naming the line;
  stale-summary    a refused run into a directory that holds a converged
                   run: summary.json says exit 2, not converged;
  lock             a second run into a directory a run is writing: refused
                   naming the first's process id; the first ends as alone;
  memory-limit     a finite body larger than ulimit -v allows: refused
                   before the solve, or stopped with exit 7; summary.json
                   parses either way;
  exit-statuses    the README's exit-status table lists every status the
                   program returns, the signals' 128 + N included.
"""
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time


def fail(message):
    sys.exit("FAILED: " + message)


def run(command, limit_mb=None, **kwargs):
    def apply():
        if limit_mb:
            resource.setrlimit(resource.RLIMIT_AS, (limit_mb << 20, limit_mb << 20))
    return subprocess.run(command, capture_output=True, text=True, preexec_fn=apply, timeout=300, **kwargs)


def summary_of(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def expect_refusal(p, pattern, out):
    if p.returncode != 2:
        fail(f"exit {p.returncode}, expected 2; stderr: {p.stderr.strip()[-400:]}")
    if not re.search(pattern, p.stderr):
        fail(f"the message does not match {pattern!r}: {p.stderr.strip()}")
    s = summary_of(out)
    if s["solver"].get("converged") is not False or s["solver"].get("exit_status") != 2:
        fail(f"summary.json does not record the refusal: {s['solver']}")


def mesh_scene(top, out, edit):
    """prm/gmsh_plate.prm with its mesh edited by @edit, both under @out."""
    os.makedirs(os.path.join(out, "case", "meshes"), exist_ok=True)
    lines = open(os.path.join(top, "prm", "meshes", "plate_with_hole.msh")).read().splitlines(True)
    open(os.path.join(out, "case", "meshes", "plate_with_hole.msh"), "w").write("".join(edit(lines)))
    scene = os.path.join(out, "case", "gmsh_plate.prm")
    shutil.copy(os.path.join(top, "prm", "gmsh_plate.prm"), scene)
    return scene


def mesh_version(dc, top, out):
    def edit(lines):
        return [("5.0 0 8\n" if l.startswith("2.2 0 8") else l) for l in lines]
    p = run([dc, "--output", out + "/run", mesh_scene(top, out, edit)], limit_mb=4096)
    expect_refusal(p, r"plate_with_hole\.msh' is not a readable 3d gmsh mesh: line 2: format version 5\.0", out + "/run")


def mesh_nan(dc, top, out):
    def edit(lines):
        start = lines.index("$Nodes\n")
        lines[start + 3] = lines[start + 3].split()[0] + " nan 0 0\n"
        return lines
    p = run([dc, "--output", out + "/run", mesh_scene(top, out, edit)], limit_mb=4096)
    expect_refusal(p, r"line 7: the node coordinate 'nan' is not a finite number", out + "/run")


def mesh_scaled(dc, top, out):
    def edit(lines):
        start = lines.index("$Nodes\n")
        for i in range(start + 2, start + 2 + int(lines[start + 1])):
            words = lines[i].split()
            lines[i] = " ".join([words[0]] + [repr(float(x) * 1e-12) for x in words[1:]]) + "\n"
        return lines
    p = run([dc, "--output", out + "/run", mesh_scene(top, out, edit)])
    expect_refusal(p, r"entry 'Loading/Depth': the stamp would pass through the body: depth 0\.03 is not "
                      r"less than the body's extent 1\.2e-12", out + "/run")
    if "building the body" in p.stdout:
        fail("the body was built before the refusal")


def self_include(dc, top, out):
    os.makedirs(out, exist_ok=True)
    scene = os.path.join(out, "loop.prm")
    other = os.path.join(out, "other.prm")
    open(scene, "w").write(open(os.path.join(top, "prm", "ball_halfspace.prm")).read() +
                           f"include {other}\n")
    open(other, "w").write(f"# included by loop.prm\ninclude {scene}\n")
    p = run([dc, "--output", out + "/run", scene])
    expect_refusal(p, r"other\.prm:2: 'include .*loop\.prm' makes a loop", out + "/run")


def stale_summary(dc, top, out):
    scene = os.path.join(top, "prm", "ball_halfspace.prm")
    if run([dc, "--output", out, scene]).returncode != 0 or not summary_of(out)["solver"]["converged"]:
        fail("the first run did not converge")
    p = run([dc, "--output", out, "--set", "Material/Shear modulus=-1", scene])
    expect_refusal(p, r"entry 'Material/Shear modulus'", out)


def lock(dc, top, out):
    scene = os.path.join(top, "prm", "ball_halfspace.prm")
    slow = ["--set", "Body/Half-space/Grid cells per side=256", "--set", "Solver/Scheme=first order",
            "--set", "Solver/Maximum iterations=200000"]
    shutil.rmtree(out, ignore_errors=True)
    first = subprocess.Popen([dc, "--output", out] + slow + [scene], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 60
        while not os.path.exists(os.path.join(out, "history.csv")) and time.time() < deadline:
            time.sleep(0.05)
        p = run([dc, "--output", out, scene])
        if p.returncode != 2 or f"process id {first.pid}" not in p.stderr:
            fail(f"the second run: exit {p.returncode}, {p.stderr.strip()!r}; expected 2 naming {first.pid}")
        if os.path.exists(os.path.join(out, "summary.json")):
            fail("the refused second run wrote summary.json into the first run's directory")
    finally:
        first.send_signal(signal.SIGTERM)
        first.wait()
    # The lock goes with the process: a run after it takes the directory.
    if run([dc, "--output", out, scene]).returncode != 0:
        fail("a run after the first was stopped could not take its directory")


def memory_limit(dc, top, out):
    scene = os.path.join(top, "prm", "ball_block.prm")
    p = run([dc, "--output", out, "--set", "Body/Finite element/Global refinements=5", scene],
            limit_mb=1500)
    if p.returncode not in (2, 7):
        fail(f"exit {p.returncode}, expected 2 (refused) or 7 (out of memory): {p.stderr.strip()[-400:]}")
    if not re.search(r"ulimit -v|out of memory", p.stderr):
        fail(f"the message does not name the memory limit: {p.stderr.strip()}")
    s = summary_of(out)
    if s["solver"].get("exit_status") != p.returncode:
        fail(f"summary.json's exit_status {s['solver'].get('exit_status')} is not {p.returncode}")


def exit_statuses(dc, top, out):
    readme = open(os.path.join(top, "README.md")).read()
    table = re.findall(r"^\| (\d+)[^|]*\|", readme, re.M)
    documented = {int(t) for t in table}
    wanted = {0, 1, 2, 3, 4, 5, 6, 7, 129, 130, 137, 143}
    missing = wanted - documented
    if missing:
        fail(f"README's exit-status table lacks {sorted(missing)}")
    header = open(os.path.join(top, "include", "dualcontact", "base", "input_error.h")).read()
    codes = {int(c) for c in re.findall(r"constexpr int \w+\s*= (\d+);", header)}
    if codes - documented:
        fail(f"ExitCode has {sorted(codes - documented)}, which README does not list")
    usage = run([dc, "--help"]).stdout
    for status in sorted(codes):
        if f"{status} " not in usage:
            fail(f"--help does not mention exit status {status}")


CHECKS = {"mesh-version": mesh_version, "mesh-nan": mesh_nan, "mesh-scaled": mesh_scaled,
          "self-include": self_include,
          "stale-summary": stale_summary, "lock": lock, "memory-limit": memory_limit,
          "exit-statuses": exit_statuses}

if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] not in CHECKS:
        sys.exit(__doc__)
    check, dc, top, out = sys.argv[1:]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out, exist_ok=True)
    CHECKS[check](dc, top, out)
    print(f"{check}: as documented")
