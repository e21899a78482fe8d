#!/usr/bin/python3
"""The FEM volume output's tensor and vectors (volume_00.*.vtu in DIR; or,
for a half-space run, the vectors of surface.vti):

  check_fem_vectors.py DIR [--slip] [--stress]

- `stress` is a dim x dim tensor, symmetric;
- `traction` (the stamp's on the body, in x1, x2, x3) is zero off contact;
  at contact points its normal part (x3) is the pressure and its
  tangential part as long as (traction_t1, traction_t2);
- with --stress, where the pressure is at least half its peak, -sigma . e3 (the stress's
  traction on S_c, whose outward normal is -e3) is that traction's x3
  part within 20 % of the peak pressure: the tensor is the body's stress,
  signs and component order included (the gradient of Q1 at the surface
  is first-order accurate, hence the band; near nu = 0.5 the stress's
  hydrostatic part oscillates from node to node, so the check is for
  compressible bodies);
In plane strain deal.II writes the plane (x1, x3) as the file's (x, y),
vectors and tensors padded to three components.
- with --slip, `slip` is as long as (slip_t1, slip_t2) at every point.
"""
import glob
import math
import os
import sys
from dualcontact import vtu as vtu_arrays

directory, want_slip, want_stress = sys.argv[1], "--slip" in sys.argv, "--stress" in sys.argv
failures = []


def expect(ok, message):
    print(("ok      " if ok else "FAILED  ") + message)
    if not ok:
        failures.append(message)


pieces = sorted(glob.glob(os.path.join(directory, "volume_00.*.vtu")))
half_space = not pieces
if half_space:
    pieces = [os.path.join(directory, "surface.vti")]
expect(all(os.path.exists(p) for p in pieces), f"field files {pieces}")
for piece in pieces:
    a = vtu_arrays.arrays(piece)
    n = len(a["pressure"])
    dim = 3
    if half_space:
        a["stress"] = [0.0] * (9 * n)  # the half-space writes its surface only
    expect(len(a["stress"]) == dim * dim * n, f"{piece}: stress is {dim} x {dim}")
    # The points: a plane-strain body lies in z = 0, as the half-space's surface does.
    plane = not half_space and all(z == 0 for z in a[""][2::3])
    x3 = 1 if plane else 2  # the file's component along the paper's x3
    tangential = [0] if plane else [0, 1]
    expect(len(a["traction"]) == dim * n, f"traction has {dim} components")
    stress = [a["stress"][dim * dim * i:dim * dim * (i + 1)] for i in range(n)]
    traction = [a["traction"][dim * i:dim * (i + 1)] for i in range(n)]
    peak_stress = max(max(abs(x) for x in s) for s in stress) or 1.0
    asymmetry = max(abs(s[d * dim + e] - s[e * dim + d]) for s in stress for d in range(dim) for e in range(dim))
    expect(asymmetry <= 1e-6 * peak_stress, f"stress symmetric (to {asymmetry / peak_stress:.1g} of its peak)")
    p_max = max(a["pressure"])
    contact = [a["contact"][i] > 0.5 for i in range(n)]
    off = max((max(abs(x) for x in traction[i]) for i in range(n) if not contact[i]), default=0.0)
    expect(off == 0.0, f"traction zero off contact ({off:.2g})")
    has_friction = "traction_t1" in a
    normal_error = tangential_error = stress_error = 0.0
    for i in range(n):
        if not contact[i]:
            continue
        t = traction[i]
        normal_error = max(normal_error, abs(t[x3] - a["pressure"][i]))
        if has_friction:
            along = math.hypot(*[t[c] for c in tangential])
            frame = math.hypot(a["traction_t1"][i], 0.0 if plane else a["traction_t2"][i])
            tangential_error = max(tangential_error, abs(along - frame))
        if a["pressure"][i] >= 0.5 * p_max:
            s = stress[i]
            stress_error = max(stress_error, abs(-s[x3 * dim + x3] - t[x3]))
    expect(normal_error <= 1e-5 * p_max, f"traction's x3 part is the pressure (to {normal_error / p_max:.1g} of the peak)")
    expect(tangential_error <= 1e-5 * p_max, f"traction's tangential part is (t1, t2) (to {tangential_error / p_max:.1g})")
    if want_stress:
        expect(stress_error <= 0.2 * p_max, f"-sigma_33 is the contact traction (to {stress_error / p_max:.2g} of the peak)")
    if want_slip:
        slip = [a["slip"][dim * i:dim * (i + 1)] for i in range(n)]
        peak = max(math.hypot(*s) for s in slip) or 1.0
        worst = max(abs(math.hypot(*slip[i]) - math.hypot(a["slip_t1"][i], 0.0 if plane else a["slip_t2"][i]))
                    for i in range(n))
        expect(peak > 0 and worst <= 1e-5 * peak, f"slip is as long as (slip_t1, slip_t2) (to {worst / peak:.1g})")
print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
