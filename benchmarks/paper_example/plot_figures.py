#!/usr/bin/python3
"""The analogues of the paper's Figs. 1-4 from dualcontact output directories.

  plot_figures.py NORMAL_GAP_DIR [LINEARIZED_DIR] [--to DIR]

NORMAL_GAP_DIR is a run of prm/ball_halfspace.prm (u_N <= delta_N), the
optional LINEARIZED_DIR one of prm/ball_halfspace_linearized.prm; runs of
finite bodies (FEM, built-in or gmsh) are drawn the same way. Writes
fig1_convergence.png and fig2_profiles.png from the first, and, given both,
fig3_pressure_conditions.png and fig4_displacement_conditions.png.
Pressures are positive magnitudes, u_z points into the body (doc/conventions.md).
"""
import argparse
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Columns by name; a file with a header only gives empty columns."""
    with open(path) as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        names = reader.fieldnames or []
    return {k: [float(r[k]) for r in rows] for k in names}


def normal_displacement(profile):
    """u_z of the half-space engine, w (along the body's normal) of the FEM."""
    return profile["u_z"] if "u_z" in profile else profile["w"]


def fig1(run, to):
    h = read_csv(os.path.join(run, "history.csv"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(h["iteration"], h["centre_pressure"], "k-", label="pressure at the centre")
    ax.set_xlabel("iteration N")
    ax.set_ylabel("centre pressure")
    ax2 = ax.twinx()
    ax2.plot(h["iteration"], h["pressure_norm"], "k--", label="||p|| = sum |p|")
    ax2.set_ylabel("||p||")
    lines = ax.get_lines() + ax2.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], loc="center right")
    ax.set_xlim(0, min(len(h["iteration"]), 60))
    ax.set_title("Fig. 1: convergence of the primal iteration")
    fig.tight_layout()
    fig.savefig(os.path.join(to, "fig1_convergence.png"), dpi=120)


def fig2(run, to):
    fig, ax = plt.subplots(figsize=(6, 4))
    files = sorted(glob.glob(os.path.join(run, "profile_iteration_*.csv")))
    for f in files:
        n = int(re.search(r"(\d+)\.csv$", f).group(1))
        p = read_csv(f)
        ax.plot(p["x"], p["pressure"], label=f"N = {n}")
    final = read_csv(os.path.join(run, "profile_final.csv"))
    if not final["x"]:
        sys.exit(f"{run}/profile_final.csv has no points: no profile to draw")
    ax.plot(final["x"], final["pressure"], "k-", lw=2, label="converged")
    if "hertz_pressure" in final:
        ax.plot(final["x"], final["hertz_pressure"], "k:", label="Hertz")
    ax.set_xlabel("x (along the diameter)")
    ax.set_ylabel("contact pressure")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 2: pressure along the diameter, by iteration")
    fig.tight_layout()
    fig.savefig(os.path.join(to, "fig2_profiles.png"), dpi=120)


def fig3_fig4(normal, linearized, to):
    a = read_csv(os.path.join(normal, "profile_final.csv"))
    b = read_csv(os.path.join(linearized, "profile_final.csv"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(b["x"], b["pressure"], "k-", label="Psi + u . grad Psi >= 0")
    ax.plot(a["x"], a["pressure"], "k--", label="u_N <= delta_N")
    ax.set_xlabel("x")
    ax.set_ylabel("contact pressure")
    ax.legend()
    ax.set_title("Fig. 3: pressure under the two conditions (4.1)")
    fig.tight_layout()
    fig.savefig(os.path.join(to, "fig3_pressure_conditions.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(b["x"], normal_displacement(b), "k-", label="u_z, Psi + u . grad Psi >= 0")
    ax.plot(a["x"], normal_displacement(a), "k--", label="u_z, u_N <= delta_N")
    if "u_x" in b:  # the FEM maps the normal component only
        ax.plot(b["x"], b["u_x"], "b-", label="u_x, Psi + u . grad Psi >= 0")
    ax.set_xlabel("x")
    ax.set_ylabel("surface displacement")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 4: displacement under the two conditions (4.1)")
    fig.tight_layout()
    fig.savefig(os.path.join(to, "fig4_displacement_conditions.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("normal_gap_run")
    parser.add_argument("linearized_run", nargs="?")
    parser.add_argument("--to", default=None, help="directory for the PNGs")
    args = parser.parse_args()
    to = args.to or args.normal_gap_run
    os.makedirs(to, exist_ok=True)
    fig1(args.normal_gap_run, to)
    fig2(args.normal_gap_run, to)
    if args.linearized_run:
        fig3_fig4(args.normal_gap_run, args.linearized_run, to)
    print("figures written to", to)


if __name__ == "__main__":
    main()
