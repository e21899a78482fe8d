#!/usr/bin/python3
"""A run on a generated random surface (OUT, of SCENE):
- parameters.prm keeps the seed, and the scene run again gives the same
  force, contact area and iterations bit for bit;
- another seed gives another contact area;
- the initial gap written to surface.vti is the surface (the table is made
  on the grid's own cells, so taken as it is): its rms slope, computed here
  spectrally with numpy, is the scene's RMS slope.

  check_random_surface.py OUT SCENE
"""
import os
import re
import sys

import numpy

import dualcontact
from dualcontact import vtu
from dualcontact.results import load_summary

out, scene = sys.argv[1], sys.argv[2]
bad = []


entries = dualcontact.scene_entries(scene)
surface = "Stamp/Random surface/"
seed, slope = entries[surface + "Seed"], float(entries[surface + "RMS slope"])
size, m = float(entries[surface + "Size"]), int(entries["Body/Half-space/Grid cells per side"])
first = load_summary(os.path.join(out, "summary.json"))
if first["stamp"] != "random surface":
    bad.append(f"the stamp is {first['stamp']!r}")
with open(os.path.join(out, "parameters.prm")) as f:
    if not any(re.match(rf"\s*set Seed\s*=\s*{seed}\s*$", line) for line in f):
        bad.append(f"parameters.prm does not keep Seed = {seed}")

again = dualcontact.run(scene, {"Output/Write VTU": "false"}).summary
for key in ("total_force", "contact_area", "iterations"):
    if again[key] != first[key]:
        bad.append(f"{key}: {first[key]!r}, then {again[key]!r} with the same seed")
other = dualcontact.run(scene, {"Stamp/Random surface/Seed": int(seed) + 1, "Output/Write VTU": "false"}).summary
if other["contact_area"] == first["contact_area"]:
    bad.append("another seed gave the same contact area")

gap = numpy.array(vtu.arrays(os.path.join(out, "surface.vti"))["initial_gap"]).reshape(m, m)
spectrum = numpy.fft.fft2(gap - gap.mean())
k = numpy.fft.fftfreq(m, d=size / m) * 2 * numpy.pi
q2 = k[None, :] ** 2 + k[:, None] ** 2
measured = numpy.sqrt((q2 * numpy.abs(spectrum) ** 2).sum()) / m**2
if abs(measured - slope) > 1e-9 * slope:
    bad.append(f"the written surface's rms slope is {measured!r}, not {slope}")
print("\n".join(bad) if bad else f"random surface: repeatable by its seed, rms slope {measured:.12g}, "
      f"contact area {first['contact_area']:.6g}")
sys.exit(1 if bad else 0)
