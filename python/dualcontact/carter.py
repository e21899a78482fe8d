"""Carter's rolling cylinder (plane strain, no coupling), against a run.

Carter's traction, with the stick strip of half-width a' = a (1 -
Q/(fP))^(1/2) at the leading edge x = -a (our material flows along +x1;
its centre at -d, d = a - a'):

    q = f p0 [(1 - x^2/a^2)^(1/2) - (a'/a) (1 - (x + d)^2/a'^2)^(1/2)],

the second term in the strip only, p0 = 2 P/(pi a), the sign of F_x
(doc/theory.md section 4). Coulomb's law only: f is the summary's
friction_coefficient.
"""
import math


def carter_traction(s):
    """Carter's q(x) and its integral from the leading edge, for a summary's a, P, F_x, f."""
    f, P, a, Fx = (s["friction_coefficient"], s["total_force"], s["contact_radius"],
                   s["tangential_force_x"])
    a_stick = a * (1 - abs(Fx) / (f * P)) ** 0.5
    d, p0 = a - a_stick, 2 * P / (math.pi * a)

    def traction(x):
        q = (1 - x * x / (a * a)) ** 0.5 if abs(x) < a else 0.
        if abs(x + d) < a_stick:
            q -= (a_stick / a) * (1 - (x + d) ** 2 / a_stick ** 2) ** 0.5
        return math.copysign(f * p0 * q, Fx)

    return traction, lambda x: integral(traction, a, x)


def hertz_pressure(s):
    """The plane-strain Hertz pressure for a summary's a and P."""
    P, a = s["total_force"], s["contact_radius"]
    p0 = 2 * P / (math.pi * a)
    return lambda x: p0 * (1 - x * x / (a * a)) ** 0.5 if abs(x) < a else 0.


def integral(function, a, x, n=2000):
    """The integral of function from -a to min(x, a), by the midpoint rule."""
    x = min(x, a)
    if x <= -a:
        return 0.
    step = (x + a) / n
    return step * sum(function(-a + (i + 0.5) * step) for i in range(n))


def carter_distribution_errors(s, points):
    """How far the force carried from the leading edge to each node departs
    from Carter's (tangential, as a fraction of Q) and Hertz's (normal, of P).

    The sums of the nodal forces (traction times area, surface_points.csv)
    up to each node, against the integrals to midway to the next node: a
    quadratic element's nodal tractions alternate from vertex to midpoint,
    the forces they add up to do not."""
    _, carried = carter_traction(s)
    pressure = hertz_pressure(s)
    a, P, Q = s["contact_radius"], s["total_force"], abs(s["tangential_force_x"])
    rows = sorted(({k: float(p[k]) for k in ("x", "pressure", "traction_t1", "area")}
                   for p in points), key=lambda p: p["x"])
    xs = [p["x"] for p in rows]
    h = min(b - a_ for a_, b in zip(xs, xs[1:]) if b - a_ > 1e-12)
    tangential = normal = worst_q = worst_p = 0.
    for p in rows:
        tangential += p["area"] * p["traction_t1"]
        normal += p["area"] * p["pressure"]
        worst_q = max(worst_q, abs(tangential - carried(p["x"] + h / 2)) / Q)
        worst_p = max(worst_p, abs(normal - integral(pressure, a, p["x"] + h / 2)) / P)
    return worst_q, worst_p
