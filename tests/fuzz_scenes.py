#!/usr/bin/python3
"""Fuzz dualcontact with mutated scenes and meshes.

  fuzz_scenes.py DUALCONTACT TOP [--seed S] [--cases N] [--jobs J]
                 [--time-limit SECONDS] [--memory-limit MB] [--report FILE]
                 [--keep DIR]

Each case takes a scene of prm/ (or of the fast list below), mutates it --
numbers pushed to extremes, NaN, subnormals, sign flips, an entry removed or
set twice, the file cut short, an include of itself, a byte-order mark; for
a mesh scene the .msh text cut, its version line, counts or a coordinate
edited -- and runs it under a time and an address-space limit. Every run
must end:
  - with a documented exit status (0, 2-7; 1 is "internal error", a bug),
    not by a signal and not by the time limit while silent (a hang); a run
    still printing progress lines at the limit is counted as slow, not failed
    (a mutation can make a scene legitimately large);
  - on exit 2, with a message naming an entry, a file or an option;
  - with a summary.json in its output directory that parses and was
    written by this run (no stale summary of an earlier one).
The same seed gives the same cases. Prints one line per failing case and a
table of outcomes; exits 1 if any case failed. The report (--report) lists
every case with its mutation and outcome, to reproduce any of them by hand.
"""
import argparse
import collections
import concurrent.futures
import json
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

# Scenes that run in about a second, so that a few hundred cases fit in CI.
FAST_SCENES = {
    "ball_halfspace.prm": [],
    "ball_halfspace_linearized.prm": [],
    "paraboloid_force.prm": [],
    "flat_punch.prm": [],
    "elliptic_expression.prm": [],
    "cattaneo_mindlin.prm": ["--set", "Body/Half-space/Grid cells per side=16"],
    "rolling_paper.prm": ["--set", "Body/Half-space/Grid cells per side=16"],
    "ball_block.prm": ["--set", "Body/Finite element/Global refinements=1"],
    "gmsh_plate.prm": [],
}
MESH_SCENE = "gmsh_plate.prm"
DOCUMENTED = {0, 2, 3, 4, 5, 6, 7}
NAMES_A_PLACE = re.compile(r"entry '|\.prm|\.json|\.msh|\.geo|--set|command line|output directory")

EXTREMES = ["1e308", "-1e308", "1e-320", "4.9e-324", "1e-308", "0", "-0", "-1", "nan", "NaN",
            "inf", "-inf", "1e30", "1e31", "1e-30", "1e-31", "1e300", "1e10", "1e-12",
            "4294967296", "99999999999999999999", "-2147483649", "", "abc", "1,2", "0x10"]


def numbers_in(line):
    return list(re.finditer(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", line))


def mutate_value(rng, value):
    """A new value for an entry: an extreme, a sign flip or a scaled number."""
    choice = rng.random()
    if choice < 0.55:
        return rng.choice(EXTREMES)
    matches = numbers_in(value)
    if not matches:
        return rng.choice(EXTREMES)
    m = rng.choice(matches)
    number = float(m.group(0))
    if choice < 0.75:
        new = repr(-number)
    else:
        new = repr(number * rng.choice([1e-12, 1e-6, 1e-3, 1e3, 1e6, 1e12, 1e150]))
    return value[:m.start()] + new + value[m.end():]


def mutate_scene(rng, text, path):
    """The mutated text of a prm scene and a description of what changed."""
    lines = text.splitlines(keepends=True)
    sets = [i for i, l in enumerate(lines) if re.match(r"\s*set\s+[^=]+=", l)]
    kind = rng.choice(["value"] * 6 + ["remove", "duplicate", "truncate", "self include", "bom",
                                       "garbage line", "unclosed subsection"])
    what = kind
    if kind == "value" and sets:
        for _ in range(rng.choice([1, 1, 2, 3])):
            i = rng.choice(sets)
            head, value = lines[i].split("=", 1)
            new = mutate_value(rng, value.strip())
            lines[i] = f"{head}= {new}\n"
            what += f" [{head.strip()} = {new}]"
    elif kind == "remove" and sets:
        i = rng.choice(sets)
        what += f" [{lines[i].strip()}]"
        del lines[i]
    elif kind == "duplicate" and sets:
        i = rng.choice(sets)
        head, value = lines[i].split("=", 1)
        lines.insert(i + 1, f"{head}= {mutate_value(rng, value.strip())}\n")
        what += f" [{lines[i + 1].strip()}]"
    elif kind == "truncate":
        cut = rng.randrange(len(text))
        return text[:cut], f"truncate [at {cut} of {len(text)}]"
    elif kind == "self include":
        lines.insert(rng.randrange(len(lines) + 1), f"include {path}\n")
    elif kind == "bom":
        return "\ufeff" + text, what
    elif kind == "garbage line":
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(["set = 3\n", "end\n", "subsection\n",
                                                              "set Nonsense = 1\n", "\x00\x01\n"]))
    elif kind == "unclosed subsection":
        lines.append("subsection Solver\n")
    return "".join(lines), what


def mutate_mesh(rng, text):
    """A damaged .msh text and what was done to it."""
    lines = text.splitlines(keepends=True)
    kind = rng.choice(["truncate", "version", "node count", "element count", "coordinate",
                       "delete lines", "binary flag"])
    if kind == "truncate":
        cut = rng.randrange(len(text))
        return text[:cut], f"mesh truncate [at {cut}]"
    index = {l.strip(): i for i, l in enumerate(lines)}
    if kind == "version":
        version = rng.choice(["5.0 0 8", "3.0 0 8", "1 0 8", "2.2 0", "x 0 8", "4.1 0 8", "99999 0 8"])
        lines[index["$MeshFormat"] + 1] = version + "\n"
        return "".join(lines), f"mesh version [{version}]"
    if kind == "binary flag":
        lines[index["$MeshFormat"] + 1] = "2.2 1 8\n"
        return "".join(lines), kind
    if kind in ("node count", "element count"):
        at = index["$Nodes" if kind == "node count" else "$Elements"] + 1
        count = rng.choice(["0", "-5", "99999999999", "1", "abc", str(10 ** 12)])
        lines[at] = count + "\n"
        return "".join(lines), f"mesh {kind} [{count}]"
    if kind == "coordinate":
        start = index["$Nodes"] + 2
        i = rng.randrange(start, index["$EndNodes"])
        words = lines[i].split()
        j = rng.randrange(1, len(words))
        words[j] = rng.choice(["nan", "inf", "-inf", "1e309", "abc", "1e-320"])
        lines[i] = " ".join(words) + "\n"
        return "".join(lines), f"mesh coordinate [line {i + 1}: {words[j]}]"
    first = rng.randrange(len(lines))
    del lines[first:first + rng.randrange(1, 20)]
    return "".join(lines), f"mesh delete lines [from {first + 1}]"


def make_case(rng, top, number, work):
    """Write case @number's files under @work; returns (scene path, extra args, description)."""
    name = rng.choice(sorted(FAST_SCENES))
    case_dir = os.path.join(work, f"case_{number:05d}")
    os.makedirs(case_dir)
    scene_text = open(os.path.join(top, "prm", name)).read()
    scene = os.path.join(case_dir, name)
    if name == MESH_SCENE:
        # The mesh beside the scene, so a relative Mesh file finds it.
        os.makedirs(os.path.join(case_dir, "meshes"))
        mesh_text = open(os.path.join(top, "prm", "meshes", "plate_with_hole.msh")).read()
        if rng.random() < 0.6:
            mesh_text, what = mutate_mesh(rng, mesh_text)
            open(os.path.join(case_dir, "meshes", "plate_with_hole.msh"), "w").write(mesh_text)
            open(scene, "w").write(scene_text)
            return scene, FAST_SCENES[name], f"{name}: {what}"
        open(os.path.join(case_dir, "meshes", "plate_with_hole.msh"), "w").write(mesh_text)
    text, what = mutate_scene(rng, scene_text, scene)
    open(scene, "w", encoding="utf-8", errors="surrogateescape").write(text)
    return scene, FAST_SCENES[name], f"{name}: {what}"


def limit(memory_mb):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory_mb << 20, memory_mb << 20))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_case(dc, scene, extra, out, time_limit, memory_mb):
    """Run one case; returns (verdict, detail). verdict "ok" or a failure kind."""
    # A stale success in the directory: the run must replace or mark it.
    os.makedirs(out, exist_ok=True)
    stale = {"solver": {"converged": True, "stop_reason": "stale"}, "warnings": []}
    json.dump(stale, open(os.path.join(out, "summary.json"), "w"))
    command = [dc, "--output", out] + extra + [scene]
    try:
        p = subprocess.run(command, capture_output=True, text=True, errors="replace",
                           timeout=time_limit, preexec_fn=limit(memory_mb), cwd=os.path.dirname(scene))
    except subprocess.TimeoutExpired as e:
        # A legitimately large scene (a mutated refinement radius that
        # refines the whole body) still prints progress lines; a hang does not.
        text = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        times = re.findall(r", ([0-9.]+) s(?:,|$)", text, re.M)
        if times and float(times[-1]) > 0.5 * time_limit:
            return "slow", f"still talking after {time_limit} s (last progress line at {times[-1]} s)"
        return "hang", f"still running after {time_limit} s, silent since {times[-1] if times else 'the start'}"
    status = p.returncode
    tail = (p.stderr.strip().splitlines() or [""])[-1][:200]
    if status < 0:
        return "crash", f"signal {-status}: {tail}"
    if status not in DOCUMENTED:
        return "undocumented exit", f"exit {status}: {tail}"
    if status == 2 and not NAMES_A_PLACE.search(p.stderr):
        return "vague message", f"exit 2: {tail}"
    try:
        summary = json.load(open(os.path.join(out, "summary.json")))
    except (OSError, ValueError) as e:
        return "no summary", f"exit {status}: {e}"
    if summary.get("solver", {}).get("stop_reason") == "stale":
        return "stale summary", f"exit {status}: the earlier summary.json is still there"
    # Only 0 and 6 (converged, a result file not written) may say converged.
    if status not in (0, 6) and summary.get("solver", {}).get("converged"):
        return "stale summary", f"exit {status} but summary.json says converged"
    return "ok", f"exit {status}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dualcontact")
    parser.add_argument("top")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--cases", type=int, default=200)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=60)
    parser.add_argument("--memory-limit", type=int, default=6000, help="MB of address space per run")
    parser.add_argument("--report")
    parser.add_argument("--keep", help="keep the cases' files in this folder")
    args = parser.parse_args()

    rng = random.Random(args.seed)
    work = args.keep or tempfile.mkdtemp(prefix="dualcontact-fuzz-")
    os.makedirs(work, exist_ok=True)
    cases = [make_case(rng, args.top, n, work) + (os.path.join(work, f"out_{n:05d}"),)
             for n in range(args.cases)]
    started = time.time()
    outcomes = collections.Counter()
    statuses = collections.Counter()
    failures = []
    rows = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_case, args.dualcontact, scene, extra, out, args.time_limit,
                               args.memory_limit) for scene, extra, _, out in cases]
        for n, (future, case) in enumerate(zip(futures, cases)):
            verdict, detail = future.result()
            outcomes[verdict] += 1
            statuses[detail.split(":")[0]] += 1
            rows.append(f"{n}\t{verdict}\t{detail}\t{case[2]}")
            if verdict not in ("ok", "slow"):
                failures.append(f"case {n} ({case[2]}): {verdict}: {detail}")
                print("FAIL:", failures[-1], flush=True)
            if (n + 1) % 50 == 0:
                print(f"  {n + 1} of {args.cases} cases, {time.time() - started:.0f} s", flush=True)
    print(f"seed {args.seed}, {args.cases} cases in {time.time() - started:.0f} s")
    for kind in ["ok", "slow", "crash", "hang", "undocumented exit", "vague message", "no summary",
                 "stale summary"]:
        print(f"  {kind:18s} {outcomes[kind]}")
    print("  exit statuses:", ", ".join(f"{k} x{v}" for k, v in sorted(statuses.items())))
    if args.report:
        os.makedirs(os.path.dirname(os.path.abspath(args.report)), exist_ok=True)
        with open(args.report, "w") as f:
            f.write("case\tverdict\tdetail\tmutation\n" + "\n".join(rows) + "\n")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
