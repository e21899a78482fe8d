#!/usr/bin/python3
"""The picture of doc/getting_started.md, from a run of prm/tet_block.prm:

  draw_manual_figure.py OUTPUT_DIR [--to doc/figures/tet_block.png]

Left, the contact pressure on the face x3 = 0 of volume_00.0.vtu, as
ParaView shows it coloured by `pressure` and seen from below; right, the
pressure along x1 from profile_final.csv beside Hertz's.
"""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402

from dualcontact import vtu as vtu_arrays
import dualcontact  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("out")
parser.add_argument("--to", default=os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                                 "doc", "figures", "tet_block.png"))
args = parser.parse_args()

fields = vtu_arrays.arrays(os.path.join(args.out, "volume_00.0.vtu"))
xyz, pressure = fields[""], fields["pressure"]
face = [(xyz[3 * i], xyz[3 * i + 1], pressure[i]) for i in range(len(pressure))
        if abs(xyz[3 * i + 2]) < 1e-12 and abs(xyz[3 * i]) < 0.36 and abs(xyz[3 * i + 1]) < 0.36]
unique = sorted(set(face))
profile = dualcontact.read_table(os.path.join(args.out, "profile_final.csv"))
summary = dualcontact.load_summary(args.out)

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
triangles = mtri.Triangulation([p[0] for p in unique], [p[1] for p in unique])
shade = left.tricontourf(triangles, [p[2] for p in unique], levels=20, cmap="viridis")
fig.colorbar(shade, ax=left, label="pressure")
left.set_aspect("equal")
left.set_xlim(-0.3, 0.3)
left.set_ylim(-0.3, 0.3)
left.set_title("pressure on S_c (x3 = 0), as ParaView shows it")
left.set_xlabel("x1")
left.set_ylabel("x2")
right.plot([r["x"] for r in profile], [r["pressure"] for r in profile], "o", ms=3, label="dualcontact")
right.plot([r["x"] for r in profile], [r["hertz_pressure"] for r in profile], "-", label="Hertz (half-space)")
right.set_xlim(-0.4, 0.4)
right.set_xlabel("x1 (x2 = 0)")
right.set_ylabel("pressure")
right.set_title(f"force {summary['total_force']:.4g} against Hertz's {summary['hertz_total_force']:.4g}")
right.legend()
fig.tight_layout()
fig.savefig(args.to, dpi=110)
print("wrote", args.to)
