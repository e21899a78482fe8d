#!/usr/bin/python3
"""A sweep's run (Loading/Sweep) against what it claims.

  check_sweep.py load DIR DC SCENE
      a force sweep: a row per force, each force reached, the approach
      rising, every point within 0.5 % of Hertz (radius, peak pressure,
      approach); fields.pvd steps through the forces; sweep.svg is a
      picture with the curve; two points solved alone (DC SCENE at that
      force, no sweep) give the row's answer; the run does not resume.
  check_sweep.py creep DIR DC SCENE
      a creep curve from free rolling: F_x = 0 there, F_x / (f P) falling
      with the creepage to the friction bound, the stick area shrinking,
      the first creepage within 5 % of Kalker's linear theory; one point
      solved alone gives the row's answer.
  check_sweep.py rough DIR DC SCENE
      a force sweep on a periodic rough surface: a row per force, each
      reached, the contact area rising and the mean gap falling with the
      load; sweep.svg draws the contact area over the mean pressure through
      every point; the last point solved alone (no sweep) gives the row's
      contact area and mean gap.
  check_sweep.py same DIR_A DIR_B TOLERANCE [IGNORED,COLUMNS]
      the two runs' sweep.csv agree, every number to TOLERANCE relative
      (of its column's largest value), as on 1 and 2 MPI ranks; columns
      named in the last argument are not compared (the residual
      max_penetration of two stamps that differ by rounding).
"""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import dualcontact

failures = []


def expect(ok, message):
    print(("ok      " if ok else "FAILED  ") + message)
    if not ok:
        failures.append(message)


def rows(directory):
    return dualcontact.Result(directory).sweep


def values_of(scene):
    """Loading/Sweep/Values as the scene file gives it."""
    for line in open(scene):
        m = re.match(r"\s*set\s+Values\s*=\s*([^#]*)", line)
        if m:
            return [v.strip() for v in m.group(1).split(",")]
    raise SystemExit(f"{scene}: no Values line")


def alone(dc, scene, directory, settings):
    """The scene solved at one load, without the sweep; its summary."""
    os.environ["DUALCONTACT"] = dc
    settings = dict(settings, **{"Loading/Sweep/Quantity": "none", "Loading/Sweep/Values": ""})
    return dualcontact.run(scene, settings, output=directory).summary


def same_answer(row, summary, keys, tolerance, what):
    for key in keys:
        a, b = row[key], summary[key]
        expect(abs(a - b) <= tolerance * abs(b), f"{what}: {key} {a:.9g} in the sweep, {b:.9g} alone "
               f"(to {tolerance:g})")


def check_pvd_and_plot(directory, times):
    text = open(os.path.join(directory, "fields.pvd")).read()
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)
    expect([float(t) for t, _ in entries] == times, f"fields.pvd steps through {times}")
    expect(all(os.path.exists(os.path.join(directory, f)) for _, f in entries), "every field file listed exists")
    svg = ElementTree.parse(os.path.join(directory, "sweep.svg")).getroot()
    lines = svg.findall(".//{http://www.w3.org/2000/svg}polyline")
    expect(len(lines) >= 1 and len(lines[0].get("points").split()) == len(times),
           "sweep.svg draws the curve through every point")


def check_no_resume(dc, directory):
    copy = directory + "_resume"
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(directory, copy)
    run = subprocess.run([dc, "--resume", copy], capture_output=True, text=True)
    expect(run.returncode == 2 and "a sweep does not resume" in run.stderr,
           f"--resume of a sweep is refused (exit {run.returncode}: {run.stderr.strip()[:120]})")


def check_load(directory, dc, scene):
    r = rows(directory)
    forces = [float(v) for v in values_of(scene)]
    expect(len(r) == len(forces), f"{len(r)} rows for {len(forces)} forces")
    for row, force in zip(r, forces):
        expect(abs(row["total_force"] / force - 1) <= 1e-6, f"force {force}: {row['total_force']:.9g} reached")
        for key in ("error_contact_radius", "error_max_pressure"):
            expect(abs(row[key]) <= 5e-3, f"force {force}: {key} {row[key]:.2g} (Hertz, 0.5 %)")
        expect(abs(row["depth"] / row["hertz_depth"] - 1) <= 5e-3, f"force {force}: approach {row['depth']:.6g}, "
               f"Hertz {row['hertz_depth']:.6g}")
    depths = [row["depth"] for row in r]
    expect(all(a < b for a, b in zip(depths, depths[1:])), "the approach rises with the force")
    check_pvd_and_plot(directory, forces)
    for p in (2, len(r) - 1):
        summary = alone(dc, scene, directory + f"_alone_{p + 1}", {"Loading/Force": forces[p]})
        same_answer(r[p], summary, ("total_force", "max_pressure", "contact_area"), 1e-6, f"force {forces[p]}")
        same_answer(r[p], summary, ("depth",), 1e-5, f"force {forces[p]}")
    check_no_resume(dc, directory)


def check_creep(directory, dc, scene):
    r = rows(directory)
    given = values_of(scene)
    expect(len(r) == len(given) and given[0] == "free" and r[0]["free_rolling"] == 1,
           f"{len(r)} rows for {len(given)} values, free rolling first")
    expect(abs(r[0]["creep_force_ratio_x"]) <= 1e-4, f"free rolling: F_x/(f P) = {r[0]['creep_force_ratio_x']:.2g}")
    ratios = [row["creep_force_ratio_x"] for row in r]
    expect(all(b < a for a, b in zip(ratios, ratios[1:])), f"F_x/(f P) falls with the creepage: {ratios}")
    expect(all(x >= -1 - 1e-9 for x in ratios) and ratios[-1] < -0.99, "up to the friction bound, not past it")
    sticks = [row["stick_area"] for row in r]
    expect(all(b <= a for a, b in zip(sticks, sticks[1:])) and sticks[-1] == 0, "the stick area shrinks to 0")
    first = r[1]
    kalker = first["kalker_linear_force_x"]
    expect(abs(first["tangential_force_x"] / kalker - 1) <= 0.05,
           f"creepage {first['longitudinal_creepage']}: F_x {first['tangential_force_x']:.6g}, Kalker linear "
           f"{kalker:.6g}")
    check_pvd_and_plot(directory, [row["longitudinal_creepage"] for row in r])
    p = len(r) // 2
    xi = r[p]["longitudinal_creepage"]
    summary = alone(dc, scene, directory + f"_alone_{p + 1}", {"Loading/Rolling/Longitudinal creepage": xi})
    same_answer(r[p], summary, ("tangential_force_x", "total_force", "stick_area"), 1e-5, f"creepage {xi}")


def check_rough(directory, dc, scene):
    table, forces = rows(directory), [float(v) for v in values_of(scene)]
    expect(len(table) == len(forces), f"a row per force ({len(table)} of {len(forces)})")
    reached = all(abs(r["total_force"] - f) <= 1e-6 * f for r, f in zip(table, forces))
    expect(reached, "each force reached")
    areas, gaps = [r["contact_area"] for r in table], [r["mean_gap"] for r in table]
    expect(all(b > a for a, b in zip(areas, areas[1:])), f"the contact area rises with the load: {areas}")
    expect(all(b < a for a, b in zip(gaps, gaps[1:])), f"the mean gap falls with the load: {gaps}")
    svg = ElementTree.parse(os.path.join(directory, "sweep.svg")).getroot()
    text = " ".join(t.text or "" for t in svg.iter("{http://www.w3.org/2000/svg}text"))
    lines = svg.findall(".//{http://www.w3.org/2000/svg}polyline")
    expect("contact area / L^2" in text and "mean pressure" in text, "sweep.svg: contact area over mean pressure")
    expect(len(lines) == 1 and len(lines[0].get("points").split()) == len(table),
           "sweep.svg draws the curve through every point")
    summary = alone(dc, scene, directory + "_alone_last", {"Loading/Force": repr(forces[-1])})
    same_answer(table[-1], summary, ("contact_area", "mean_gap"), 1e-6, "the last force")


def check_same(a, b, tolerance, ignored=()):
    ra, rb = rows(a), rows(b)
    expect(len(ra) == len(rb), f"{len(ra)} and {len(rb)} rows")
    for key in ra[0]:
        if key in ("iterations", "point") or key in ignored:
            continue
        scale = max(abs(row[key]) for row in ra if row[key] is not None) or 1.0
        worst = max(abs(x[key] - y[key]) for x, y in zip(ra, rb) if x[key] is not None)
        expect(worst <= tolerance * scale, f"{key}: differs by {worst / scale:.2g} of its largest value")


mode = sys.argv[1]
if mode == "load":
    check_load(*sys.argv[2:5])
elif mode == "creep":
    check_creep(*sys.argv[2:5])
elif mode == "rough":
    check_rough(*sys.argv[2:5])
else:
    check_same(sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5].split(",") if len(sys.argv) > 5 else ())
print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
