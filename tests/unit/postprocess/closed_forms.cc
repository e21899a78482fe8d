// The closed forms the solver is judged by (Hertz, the flat punch, E*),
// checked on their own before any comparison leans on them: the pressure
// integrates to the force, the surface displacement closes the gap inside the
// contact and agrees with the Boussinesq superposition of the pressure
// outside it, and the punch force gives the punch its depth.

#include <dualcontact/postprocess/closed_forms.h>

#include "../check.h"

#include <cmath>
#include <functional>

using namespace dualcontact;

namespace
{
  // Surface displacement into a half-space at distance r from the centre of
  // an axisymmetric pressure on the disc rho < a: the point-load kernel
  // 1 / (pi E* |x - xi|) summed over the disc. The substitution rho = a sin(t)
  // takes both the Hertz sqrt and the punch's inverse sqrt out of the
  // integrand; the angle rule is the periodic trapezoid (spectrally accurate).
  double boussinesq_superposition(const std::function<double(double)> &pressure_times_cos,
                                  const double a, const double r, const double E)
  {
    const unsigned int n_t = 400, n_phi = 400;
    double sum = 0;
    for (unsigned int i = 0; i < n_t; ++i)
      {
        const double t = (i + 0.5) * (M_PI / 2) / n_t; // midpoint rule in t
        const double rho = a * std::sin(t);
        for (unsigned int j = 0; j < n_phi; ++j)
          {
            const double phi = 2 * M_PI * j / n_phi;
            const double distance =
              std::sqrt(r * r + rho * rho - 2 * r * rho * std::cos(phi));
            // dA = rho d(rho) d(phi), d(rho) = a cos(t) dt
            sum += pressure_times_cos(t) * rho * a / (M_PI * E * distance);
          }
      }
    return sum * (M_PI / 2 / n_t) * (2 * M_PI / n_phi);
  }
} // namespace

int main()
{
  // E* = E / (1 - nu^2) with E = 2 G (1 + nu).
  for (const double nu : {-0.5, 0.0, 0.3, 0.49})
    {
      const double G = 1.7, E = 2 * G * (1 + nu);
      CHECK_CLOSE(ClosedForms::contact_modulus(G, nu), E / (1 - nu * nu), 1e-12);
    }

  const double R = 1.3, depth = 0.04, E = ClosedForms::contact_modulus(1.0, 0.3);
  const auto hertz = ClosedForms::hertz_from_depth(R, depth, E);
  const double a = hertz.contact_radius;

  // The Hertz pressure integrates to the Hertz force (r = a sin t).
  {
    const unsigned int n = 2000;
    double force = 0;
    for (unsigned int i = 0; i < n; ++i)
      {
        const double t = (i + 0.5) * (M_PI / 2) / n, r = a * std::sin(t);
        force += hertz.pressure(r) * 2 * M_PI * r * a * std::cos(t);
      }
    force *= (M_PI / 2) / n;
    CHECK_CLOSE(force, hertz.total_force, 1e-6 * hertz.total_force);
  }

  // Inside the contact the body meets the paraboloid: u(r) = delta - r^2/(2R).
  for (const double s : {0.0, 0.3, 0.7, 0.999})
    CHECK_CLOSE(hertz.displacement(s * a, E), depth - s * s * a * a / (2 * R), 1e-12);

  // Outside: the displacement formula is the Boussinesq superposition of the
  // Hertz pressure (p0 cos t on rho = a sin t), and it decays like a point load.
  {
    const auto p_cos = [&](const double t) { return hertz.max_pressure * std::cos(t) * std::cos(t); };
    for (const double s : {1.2, 1.5, 3.0})
      {
        const double exact = hertz.displacement(s * a, E);
        CHECK_CLOSE(boussinesq_superposition(p_cos, a, s * a, E), exact, 1e-5 * exact);
      }
    const double far = 300 * a;
    CHECK_CLOSE(hertz.displacement(far, E) * M_PI * E * far / hertz.total_force, 1.0, 1e-5);
    CHECK_CLOSE(hertz.displacement(a * (1 + 1e-9), E), hertz.displacement(a, E), 1e-8 * depth);
  }

  // Force control inverts depth control.
  {
    const auto back = ClosedForms::hertz_from_force(R, hertz.total_force, E);
    CHECK_CLOSE(back.depth, depth, 1e-12);
    CHECK_CLOSE(back.contact_radius, a, 1e-12);
    CHECK_CLOSE(back.max_pressure, hertz.max_pressure, 1e-12);
    CHECK(ClosedForms::hertz_from_depth(R, -0.1, E).total_force == 0);
  }

  // Flat punch of radius b: its pressure F / (2 pi b sqrt(b^2 - r^2))
  // (cos t cancels the inverse sqrt) pushes the centre down by the depth.
  {
    const double b = 0.25, punch_depth = 0.01;
    const double F = ClosedForms::flat_punch_force(b, punch_depth, E);
    const auto p_cos = [&](double) { return F / (2 * M_PI * b * b); };
    CHECK_CLOSE(boussinesq_superposition(p_cos, b, 0.0, E), punch_depth, 1e-6 * punch_depth);
    CHECK(ClosedForms::flat_punch_force(b, -0.01, E) == 0);
  }

  return test::finish();
}
