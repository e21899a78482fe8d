#include <dualcontact/postprocess/closed_forms.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  namespace ClosedForms
  {
    double contact_modulus(const double G, const double nu)
    {
      return 2 * G / (1 - nu);
    }

    double Hertz::pressure(const double r) const
    {
      return r < contact_radius ? max_pressure * std::sqrt(1 - r * r / (contact_radius * contact_radius)) : 0.;
    }

    double Hertz::displacement(const double r, const double E) const
    {
      const double a = contact_radius, p0 = max_pressure;
      if (a == 0)
        return 0;
      if (r <= a)
        return M_PI * p0 * (2 * a * a - r * r) / (4 * a * E);
      return p0 / (2 * a * E) *
             ((2 * a * a - r * r) * std::asin(a / r) + r * a * std::sqrt(1 - a * a / (r * r)));
    }

    Hertz hertz_from_depth(const double R, const double depth, const double E)
    {
      if (depth <= 0)
        return {0, 0, 0, depth};
      const double a = std::sqrt(R * depth);
      return {a, 4. / 3. * E * std::sqrt(R) * std::pow(depth, 1.5),
              2 * E * a / (M_PI * R), depth};
    }

    Hertz hertz_from_force(const double R, const double force, const double E)
    {
      const double depth = std::pow(3 * force / (4 * E * std::sqrt(R)), 2. / 3.);
      return hertz_from_depth(R, depth, E);
    }

    double flat_punch_force(const double a, const double depth, const double E)
    {
      return depth > 0 ? 2 * a * E * depth : 0.;
    }

    KalkerCoefficients kalker_circular(const double nu)
    {
      const double table_nu[3] = {0, 0.25, 0.5}, c11[3] = {3.40, 4.12, 5.20},
                   c22[3] = {3.40, 3.67, 3.98}, c23[3] = {1.33, 1.47, 1.63};
      const unsigned int i = nu < 0.25 ? 0 : 1;
      const double       t = (std::clamp(nu, 0., 0.5) - table_nu[i]) / 0.25;
      const auto   between = [&](const double(&c)[3]) { return c[i] + t * (c[i + 1] - c[i]); };
      return {between(c11), between(c22), between(c23)};
    }
  } // namespace ClosedForms
} // namespace dualcontact
