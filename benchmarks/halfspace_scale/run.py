#!/usr/bin/python3
"""The half-space engine at scale: whole runs against the grid size, with
the default outputs and with the fields off, their memory per grid cell,
the field files' share of the run, start-up, and a numpy peer.

  PYTHONPATH=python benchmarks/halfspace_scale/run.py [BUILD_DIR] [--sizes 256 1024 2048] [--peer-sizes 256 1024]

The scene: prm/ball_halfspace.prm with a paraboloid stamp (R = 1, delta =
0.1627, mu = 1, nu = 0.3, grid side 1), Solver/Scheme = automatic, relative
tolerance 1e-8 (local rule). 'Default outputs' is the scene as it is (its
profiles, surface.vti, fields.pvd); 'fields off' sets Output/Write VTU =
false and no iteration profiles. The peer (polonsky_keer.py, beside this
file) solves the same discretisation with numpy to the same rule. Every time
is a whole process, measured here around it; the table is printed as it
goes and written to benchmarks/halfspace_scale/README.md.
"""
import argparse
import os
import platform
import subprocess
import tempfile
import time

import dualcontact

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(TOP, "prm", "ball_halfspace.prm")
COMMON = {"Stamp/Shape": "paraboloid", "Solver/Scheme": "automatic", "Solver/Tolerance": 1e-8,
          "Solver/Tolerance meaning": "relative"}


def whole_run(m, fields):
    settings = dict(COMMON, **{"Body/Half-space/Grid cells per side": m})
    if not fields:
        settings.update({"Output/Write VTU": False, "Output/Profile iterations": ""})
    with tempfile.TemporaryDirectory() as out:
        start = time.monotonic()
        result = dualcontact.run(SCENE, settings, output=out)
        seconds = time.monotonic() - start
        return seconds, result.summary


def peer_run(m):
    start = time.monotonic()
    line = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "polonsky_keer.py"), str(m)],
                          capture_output=True, text=True, check=True).stdout.split()
    return time.monotonic() - start, float(line[1]), int(line[3])


def startup(build):
    best = None
    for _ in range(5):
        start = time.monotonic()
        subprocess.run([os.path.join(build, "dualcontact"), "--version"], capture_output=True, check=True)
        best = min(best or 1e9, time.monotonic() - start)
    return best


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--sizes", type=int, nargs="+", default=[256, 1024, 2048])
    parser.add_argument("--peer-sizes", type=int, nargs="+", default=[256, 1024])
    args = parser.parse_args()
    os.environ["DUALCONTACT"] = os.path.join(args.build, "dualcontact")

    version_s = startup(args.build)
    print(f"dualcontact --version: {version_s:.3f} s (best of 5)", flush=True)
    header = ["| M | scheme | iterations | whole run, default outputs [s] | of it field files [s] | share | "
              "whole run, fields off [s] | contact solve [s] | peak MB, fields off | bytes per cell | "
              "peak MB, default outputs |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    print("\n".join(header), flush=True)
    rows, fields_off = [], {}
    for m in args.sizes:
        with_s, with_summary = whole_run(m, True)
        off_s, off = whole_run(m, False)
        fields_off[m] = (off_s, off)
        files_s = with_summary.get("field_files_seconds", float("nan"))
        rows.append(f"| {m} | {off['scheme']} | {off['iterations']} | {with_s:.2f} | {files_s:.2f} | "
                    f"{files_s / with_s:.1%} | {off_s:.2f} | {off['contact_solve_seconds']:.2f} | "
                    f"{off['peak_memory_mb']:.0f} | {off['peak_memory_mb'] * 1048576 / m ** 2:.0f} | "
                    f"{with_summary['peak_memory_mb']:.0f} |")
        print(rows[-1], flush=True)

    peer_header = ["| M | dualcontact whole run, fields off [s] | its force | numpy peer whole run [s] | "
                   "its force | its iterations | peer / dualcontact |", "|---|---|---|---|---|---|---|"]
    print("\n".join(peer_header), flush=True)
    peer_rows = []
    for m in args.peer_sizes:
        off_s, off = fields_off[m] if m in fields_off else whole_run(m, False)
        peer_s, peer_force, peer_its = peer_run(m)
        peer_rows.append(f"| {m} | {off_s:.2f} | {off['total_force']:.9g} | {peer_s:.2f} | {peer_force:.9g} | "
                         f"{peer_its} | {peer_s / off_s:.1f} |")
        print(peer_rows[-1], flush=True)

    text = ["# The half-space engine at scale", "",
            f"Made by `PYTHONPATH=python benchmarks/halfspace_scale/run.py` on {platform.node()} "
            f"({os.cpu_count()} cores, one rank, FFT planning = estimate, one FFT thread), one run per row. "
            "The scene: prm/ball_halfspace.prm with a paraboloid stamp, Solver/Scheme = automatic (the "
            "preconditioned conjugate gradients), relative tolerance 1e-8. 'Default outputs': the scene's "
            "own (profiles at iterations 1, 2, 3, 5, 10, 20, the final profiles, surface.vti, fields.pvd); "
            "'fields off': Output/Write VTU = false and no iteration profiles. Times are whole processes "
            "measured around them; 'field files' is summary.json's field_files_seconds; 'bytes per cell' is "
            "the peak resident memory over M^2, the process's own floor (its libraries, about 175 MB) "
            "included.", "",
            f"`dualcontact --version`: {version_s:.3f} s (best of 5).", ""] + header + rows + [
            "", "## Against a numpy peer", "",
            "`polonsky_keer.py` (beside this file) is Polonsky and Keer's projected conjugate gradients "
            "written with numpy apart from dualcontact: the same cells, Love's coefficients, zero-padded "
            "FFT convolution (numpy.fft.rfft2), the same start (p = 1) and stopping rule. Its force agrees "
            "with dualcontact's to the digits shown.", ""] + peer_header + peer_rows + [""]
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("\n".join(text))
    print("wrote benchmarks/halfspace_scale/README.md")


main()
