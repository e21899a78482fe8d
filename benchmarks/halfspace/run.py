#!/usr/bin/python3
"""Speed/accuracy of the half-space engine: a rigid paraboloid (R = 1,
delta = 0.1627, mu = 1, nu = 0.3) on grids M = 16 ... 512 of side 1, primal
iteration, normal-gap condition, local stopping rule eps = 1e-6.

  benchmark_halfspace.py [BUILD_DIR] [--max-m 512]

Prints a table and writes it to benchmarks/halfspace/README.md. Each M is its own
process, so the peak memory column is that run's alone.
"""
import argparse
import os
import platform

from dualcontact import study

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PRM = os.path.join(TOP, "prm")


def run(build, m, application, scheme="first order"):
    return study.run(build, os.path.join(PRM, "ball_halfspace.prm"), {
        "Stamp/Shape": "paraboloid",
        "Body/Half-space/Grid cells per side": m,
        "Body/Half-space/Influence matrix application": application,
        # The fastest transforms: speed is what this table measures.
        "Body/Half-space/FFT planning": "measure",
        "Solver/Scheme": scheme,
        "Output/Profile iterations": 1})


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default=os.path.join(TOP, "build"))
    parser.add_argument("--max-m", type=int, default=512)
    args = parser.parse_args()

    header = ("| M | [B] | iterations | wall s | ms per [B] | peak MB | [B] MB "
              "| force err | p_max err | radius err |")
    rule = "|" + "---|" * 10
    rows, scheme_rows = [], []
    m = 16
    while m <= args.max_m:
        for application in (["dense", "fft"] if m <= 32 else ["fft"]):
            s = run(args.build, m, application)
            rows.append(
                f"| {m} | {application} | {s['iterations']} | {s['wall_seconds']:.2f} "
                f"| {1e3 * s['seconds_per_application']:.3f} | {s['peak_memory_mb']:.0f} "
                f"| {s['operator_memory_mb']:.1f} | {s['error_total_force']:+.2e} "
                f"| {s['error_max_pressure']:+.2e} | {s['error_contact_radius']:+.2e} |")
            print(rows[-1], flush=True)
        # The same grid under the other schemes.
        for scheme in ("accelerated", "conjugate gradient"):
            a = run(args.build, m, "fft", scheme)
            scheme_rows.append(
                f"| {m} | {scheme} | {s['iterations']} | {a['iterations']} "
                f"| {a['iterations'] / s['iterations']:.2f} "
                f"| {a['operator_applications'] / s['operator_applications']:.2f} "
                f"| {s['wall_seconds']:.2f} "
                f"| {a['wall_seconds']:.2f} | {a['total_force'] / s['total_force'] - 1:+.1e} "
                f"| {a['max_pressure'] / s['max_pressure'] - 1:+.1e} |")
            print(scheme_rows[-1], flush=True)
        m *= 2

    text = "\n".join([
        "# Half-space engine: speed and accuracy",
        "",
        "Made by `benchmarks/halfspace/run.py` (README, Benchmarks) on "
        f"{platform.node() or 'this machine'}, {os.cpu_count()} cores, one process "
        "per row, FFT plans by measurement (Body/Half-space/FFT planning = "
        "measure; the default, estimate, is reproducible to the last bit and "
        "about 1.6 times slower per transform at M = 512). A rigid paraboloid "
        "(R = 1) pressed delta = 0.1627 into a "
        "half-space (mu = 1, nu = 0.3), grid of side 1 with M x M cells, primal "
        "iteration (1.3) with rho = 0.9 of the stable limit, local stopping rule "
        "eps = 1e-6. Errors are relative to Hertz; the contact radius is "
        "sqrt(area in contact / pi). 'ms per [B]' is one application of the "
        "influence matrix (normal block), 'peak MB' the process's high-water "
        "mark (VmHWM), '[B] MB' what the operator itself holds.",
        "",
        header, rule, *rows, "",
        "## The schemes against the first-order one",
        "",
        "On the same FFT runs: `Solver/Scheme = accelerated` (Nesterov momentum, "
        "restarted when a step goes uphill or the steps shrink; 0.9 of its own "
        "limit 1/lambda_max) and `conjugate gradient` (projected conjugate "
        "gradients after Polonsky and Keer: no step, two [B] applications per "
        "iteration, so the ratio of applications is the fair one). The last two "
        "columns are the scheme's answer relative to the first-order one (all "
        "stop at eps = 1e-6, so they agree to about that).",
        "",
        "| M | scheme | first-order iterations | its iterations | ratio "
        "| ratio of [B] applications | first-order wall s | its wall s | force diff | p_max diff |",
        "|" + "---|" * 10, *scheme_rows, ""])
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write(text)
    print("written to benchmarks/halfspace/README.md")


if __name__ == "__main__":
    main()
