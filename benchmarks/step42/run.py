#!/usr/bin/python3
"""dualcontact against deal.II's step-42 on step-42's own scene (benchmarks/step42/README.md).

  benchmark_step42.py [BUILD_DIR] [--levels 3 4 5] [--ranks 1 2] [--repeats 5]

Builds Debian's step-42 (package libdeal.ii-doc) under BUILD_DIR/step42 with
its yield stress raised to 1e10, so that it stays elastic, and without its
graphical output, then runs both programs on the same globally refined
meshes of the unit cube (2^L cells per side, Q1): step-42 with
"number of initial refinements = L" and one cycle, dualcontact with
prm/step42_cube.prm at L global refinements and no local ones. Tabulates
dofs, the contact force, the wall time of the whole process and the peak
resident memory, on 1 and 2 ranks, and each force against the limit
extrapolated from the three finest levels of the same program.
"""
import argparse
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

from dualcontact import study
import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")
SOURCE = "/usr/share/doc/libdeal.ii-doc/examples/step-42"
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def build_step42(build):
    target = os.path.join(build, "step42")
    program = os.path.join(target, "build", "step-42")
    if os.path.exists(program):
        return program
    if not os.path.exists(os.path.join(SOURCE, "step-42.cc")):
        sys.exit(f"benchmark_step42.py: {SOURCE}/step-42.cc not found: "
                 "apt-get install -y libdeal.ii-doc")
    source = os.path.join(target, "source")
    shutil.copytree(SOURCE, source, dirs_exist_ok=True)
    path = os.path.join(source, "step-42.cc")
    with open(path) as f:
        text = f.read()
    patched = text.replace("sigma_0(400.0)", "sigma_0(1e10)")
    patched = patched.replace("output_results(current_refinement_cycle);",
                              "// output_results(current_refinement_cycle); (benchmark: no output)")
    if patched.count("1e10") < 1 or "benchmark: no output" not in patched:
        sys.exit("benchmark_step42.py: step-42.cc is not the version this script knows how to patch")
    with open(path, "w") as f:
        f.write(patched)
    print("building step-42 (elastic, no graphical output) ...", flush=True)
    subprocess.run(["cmake", "-S", source, "-B", os.path.join(target, "build"),
                    "-DCMAKE_BUILD_TYPE=Release"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["make", "-C", os.path.join(target, "build"), "-j2"], check=True,
                   stdout=subprocess.DEVNULL)
    return program


def timed(ranks, cmd, cwd, env=ENV):
    """Run @p cmd on @p ranks ranks, each rank under /usr/bin/time; (stdout, wall
    seconds, the largest rank's peak resident set in MB, measured alike for both
    programs by the kernel). Each rank appends its line to one file: through
    mpirun the ranks' stderr may interleave within a line."""
    with tempfile.NamedTemporaryFile(suffix=".rss") as peaks_file:
        cmd = ["/usr/bin/time", "-a", "-o", peaks_file.name, "-f", "peak-rss-kb %M"] + cmd
        if ranks > 1:
            cmd = dualcontact.runner.mpirun(ranks) + cmd
        start = time.time()
        run = subprocess.run(cmd, cwd=cwd, env=env, check=True, capture_output=True, text=True)
        wall = time.time() - start
        with open(peaks_file.name) as f:
            peaks = [int(kb) for kb in re.findall(r"peak-rss-kb (\d+)", f.read())]
    if len(peaks) != ranks:
        sys.exit(f"benchmark_step42.py: {len(peaks)} peak-memory lines from {ranks} rank(s): {cmd}")
    return run.stdout, wall, max(peaks) / 1024.


def run_step42(program, level, ranks, huge_pages=False):
    """step-42 as Debian builds it, or with glibc's heap on transparent huge
    pages, as the dualcontact command runs its solver (app/launcher.cc)."""
    work = tempfile.mkdtemp()
    with open(os.path.join(work, "run.prm"), "w") as f:
        f.write("set polynomial degree = 1\n"
                f"set number of initial refinements = {level}\n"
                "set number of cycles = 1\nset refinement strategy = global\n"
                "set obstacle = sphere\nset output directory = out\n")
    os.makedirs(os.path.join(work, "out"), exist_ok=True)
    env = dict(ENV, GLIBC_TUNABLES="glibc.malloc.hugetlb=1") if huge_pages else ENV
    out, wall, rss = timed(ranks, [program, "run.prm"], work, env)
    force = float(re.findall(r"Contact force = (\S+)", out)[-1])
    dofs = int(re.findall(r"Number of degrees of freedom: (\d+)", out)[-1])
    newton = len(re.findall(r"Newton iteration", out))
    return {"dofs": dofs, "force": force, "wall": wall, "memory": rss, "steps": newton}


def run_dualcontact(build, level, ranks):
    out_dir = tempfile.mkdtemp()
    cmd = [os.path.join(build, "dualcontact"), "--output", out_dir,
           "--set", f"Body/Finite element/Global refinements={level}",
           "--set", "Body/Finite element/Local refinements=0",
           "--set", "Output/Write VTU=false", os.path.join(TOP, "prm", "step42_cube.prm")]
    _, wall, rss = timed(ranks, cmd, TOP)
    s = dualcontact.load_summary(os.path.join(out_dir, "summary.json"))
    return {"dofs": s["dofs"], "force": s["total_force"], "wall": wall,
            "memory": rss, "steps": s["iterations"], "solves": s["elastic_solves"],
            "cg": s["linear_iterations"], "cold_cg": s["first_solve_iterations"],
            "setup": s["setup_seconds"] + s["assembly_seconds"], "solve_s": s["solve_seconds"],
            "scheme": s["scheme"]}


def pair_ratios(walls, peer, ranks, level):
    """dualcontact's time over @p peer's, run by run: the runs were taken in
    turn, so each pair met the same machine."""
    pairs = sorted(b / a for a, b in zip(walls[(peer, ranks, level)], walls[("dualcontact", ranks, level)]))
    return f"run by run {pairs[0]:.2f} to {pairs[-1]:.2f}, median {pairs[len(pairs) // 2]:.2f}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--levels", type=int, nargs="+", default=[3, 4, 5])
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--repeats", type=int, default=5,
                        help="runs of each program per row, taken in turn; the shortest counts")
    args = parser.parse_args()
    program = build_step42(os.path.abspath(args.build))
    results, walls = {}, {}
    for ranks in args.ranks:
        for level in args.levels:
            programs = [("step-42", lambda: run_step42(program, level, ranks)),
                        ("dualcontact", lambda: run_dualcontact(args.build, level, ranks))]
            if level == args.levels[-1]:
                programs.append(("step-42 huge pages", lambda: run_step42(program, level, ranks, True)))
            for repeat in range(args.repeats):
                for name, run in programs:
                    r = run()
                    print(f"{name:18s} ranks {ranks} level {level} run {repeat + 1}: {r['dofs']} dofs, "
                          f"force {r['force']:.6g}, {r['wall']:.3g} s, {r['memory']:.0f} MB, "
                          f"{r['steps']} iterations", flush=True)
                    walls.setdefault((name, ranks, level), []).append(r["wall"])
                    best = results.get((name, ranks, level))
                    if best is None or r["wall"] < best["wall"]:
                        results[(name, ranks, level)] = r
    lines = ["# dualcontact against deal.II's step-42", "",
             f"Made by `benchmarks/step42/run.py` on {platform.node()} ({os.cpu_count()} cores). "
             "step-42's scene made elastic (yield stress 1e10, no graphical output): the unit "
             "cube, base fixed, sides held in the contact plane, a sphere R = 0.6 pressed "
             "0.01, E = 200000, nu = 0.3, Q1 on 2^L cells per side, global refinement. "
             "step-42 solves by a primal-dual active set (Newton) step with its AMG rebuilt "
             "at every step; dualcontact by the scheme prm/step42_cube.prm sets "
             f"('{results[('dualcontact', args.ranks[0], args.levels[0])]['scheme']}', "
             "relative tolerance 1e-6): the primal-dual active-set step, each step one "
             "elastic solve with the contact set held, one matrix and one AMG for every "
             "set (doc/theory.md section 9). Wall: the whole process, the shortest of "
             f"{args.repeats} runs of each program taken in turn (the machine is shared and "
             "noisy; the other columns are those of that run). Open MPI without "
             "--oversubscribe where the ranks fit the cores (dualcontact.runner.mpirun). "
             "'iterations': Newton steps of step-42, "
             "iterations of dualcontact. The error is against the limit extrapolated "
             "from the three finest levels of the same program.", "",
             "| ranks | L | dofs | step-42 force | dualcontact force | step-42 s | dualcontact s | "
             "time ratio | step-42 MB | dualcontact MB | iterations (step-42 / dualcontact) | "
             "error step-42 | error dualcontact |",
             "|" + "---|" * 13]
    for ranks in args.ranks:
        limits = {}
        for name in ("step-42", "dualcontact"):
            forces = [results[(name, ranks, level)]["force"] for level in args.levels]
            limits[name] = study.richardson_limit(forces)[0] if len(forces) >= 3 else forces[-1]
        for level in args.levels:
            a, b = results[("step-42", ranks, level)], results[("dualcontact", ranks, level)]
            lines.append(f"| {ranks} | {level} | {a['dofs']} | {a['force']:.6g} | {b['force']:.6g} | "
                         f"{a['wall']:.3g} | {b['wall']:.3g} | {b['wall'] / a['wall']:.2f} | "
                         f"{a['memory']:.0f} | {b['memory']:.0f} | {a['steps']} / {b['steps']} | "
                         f"{a['force'] / limits['step-42'] - 1:+.2e} | "
                         f"{b['force'] / limits['dualcontact'] - 1:+.2e} |")
    coarse_limit = study.richardson_limit([results[("dualcontact", args.ranks[0], l)]["force"] for l in args.levels])[0]
    agree = max(abs(results[("dualcontact", r, l)]["force"] / results[("step-42", r, l)]["force"] - 1)
                for r in args.ranks for l in args.levels)
    finest = args.levels[-1]
    lines += ["", f"- The two programs' forces agree to {agree:.1e} (relative) on every mesh and "
              "rank count: the scene, its boundary conditions and the contact answer are "
              "step-42's."]
    for ranks in args.ranks:
        a, b = results[("step-42", ranks, finest)], results[("dualcontact", ranks, finest)]
        lines.append(f"- {ranks} rank(s), L = {finest} ({a['dofs']} dofs): dualcontact takes "
                     f"{b['wall'] / a['wall']:.2f} times step-42's time and {b['memory'] / a['memory']:.2f} "
                     f"times its memory, in {b['steps']} iterations ({b['solves']} elastic solves, "
                     f"{b['cg']} CG iterations in all, {b['cold_cg']} in the first) against "
                     f"{a['steps']} Newton steps; of its time, "
                     f"{b['setup']:.2f} s went to the mesh, the matrix and the AMG, {b['solve_s']:.2f} s "
                     "to the elastic solves.")
    verdicts = []
    for r in args.ranks:
        ratio = results[("dualcontact", r, finest)]["wall"] / results[("step-42", r, finest)]["wall"]
        verdicts.append(f"{'met' if ratio <= 1 / 3 else 'not met'} on {r} rank(s) ({ratio:.2f}; "
                        f"{pair_ratios(walls, 'step-42', r, finest)})")
    lines += [f"- The target of issue 8 (3 times faster than step-42 at the same mesh, L = {finest}) is "
              f"{', '.join(verdicts)}. Both programs take the same "
              "kind of step: a Newton step of the active-set method, one elastic solve with "
              "the contact set held. step-42 assembles its matrix and builds its AMG again "
              "at every step and solves each step to 1e-2 of its Newton residual. dualcontact "
              "builds them once, assembles again only the cells at the nodes whose line moved, "
              "starts each solve from the projection onto the last solutions, and solves a new "
              "set to 1e-3 of its load, the set that repeats to the full tolerance "
              "(doc/theory.md section 9). What is left of dualcontact's time is mostly fixed "
              "cost: the mesh, the matrix and the AMG, built once from the translations as "
              "step-42's is (Body/Finite element/AMG modes; the seconds are in the lines above).",
              "- Huge pages: the dualcontact command runs its solver with glibc's heap on "
              "transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, app/launcher.cc; "
              "doc/theory.md section 9). step-42 given the same setting, at L = "
              f"{finest}: " + "; ".join(
                  f"{r} rank(s) {results[('step-42 huge pages', r, finest)]['wall']:.3g} s against "
                  f"{results[('step-42', r, finest)]['wall']:.3g} s, dualcontact "
                  f"{results[('dualcontact', r, finest)]['wall'] / results[('step-42 huge pages', r, finest)]['wall']:.2f}"
                  f" times that ({pair_ratios(walls, 'step-42 huge pages', r, finest)})"
                  for r in args.ranks) + ".",
              "- Memory: the peak resident set of the largest rank, as /usr/bin/time reports it "
              "for either program (the kernel's maximum RSS).",
              "- The extrapolated limit is rough while the coarsest level is far from the "
              f"asymptotic range (L = {args.levels[0]}: "
              f"{results[('dualcontact', args.ranks[0], args.levels[0])]['force'] / coarse_limit - 1:+.0%}).", ""]
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    print("wrote benchmarks/step42/README.md")


if __name__ == "__main__":
    main()
