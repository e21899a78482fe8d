// The half-space engine against Hertz: a rigid paraboloid pressed into a
// half-space, normal-gap condition, primal iteration, M = 16 ... 128.
// Piecewise-constant pressure with centre collocation: the peak pressure
// converges at second order in h, the total force at least that fast once
// asymptotic, and the contact radius (read from the number of cells in
// contact, so the edge is known to within a cell) at first order.

#include <dualcontact/postprocess/closed_forms.h>

#include "../../check.h"
#include "../../halfspace_problem.h"

using namespace dualcontact;

namespace
{
  struct Errors
  {
    double force, pressure, radius;
    unsigned iterations;
  };

  Errors solve(const unsigned m)
  {
    const double G = 1, nu = 0.3, R = 1, depth = 0.1627;
    test::HalfSpaceProblem problem(m, "paraboloid", Condition::normal_gap, depth, G, nu, true);
    const SurfaceGrid     &grid   = problem.grid;
    auto                   primal = problem.form(Algorithm::primal);
    MonitorSettings        settings = test::tight_settings();
    settings.tolerance              = 1e-10;
    settings.max_iterations         = 100000;
    const auto             solution = test::solve(*primal, settings);
    const IterationResult &r        = solution.result;
    const Vector<double>  &p        = solution.pressure;
    CHECK(r.converged);

    double force = 0, pmax = 0, area = 0;
    for (unsigned k = 0; k < grid.n_cells(); ++k)
      {
        force += -p[k] * grid.cell_area();
        pmax = std::max(pmax, -p[k]);
        area += (p[k] < 0) * grid.cell_area();
      }
    const auto hertz = ClosedForms::hertz_from_depth(R, depth, ClosedForms::contact_modulus(G, nu));
    return {std::abs(force / hertz.total_force - 1), std::abs(pmax / hertz.max_pressure - 1),
            std::abs(std::sqrt(area / M_PI) / hertz.contact_radius - 1), r.iterations};
  }

  /** Least-squares slope of log(error) against log(h). */
  double rate(const std::vector<double> &h, const std::vector<double> &e)
  {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = h.size();
    for (unsigned i = 0; i < h.size(); ++i)
      {
        const double x = std::log(h[i]), y = std::log(e[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }
} // namespace

int main()
{
  std::vector<double> h, force, pressure, radius;
  for (const unsigned m : {16u, 32u, 64u, 128u})
    {
      const Errors e = solve(m);
      std::cout << "M = " << m << ": force error " << e.force << ", max pressure error "
                << e.pressure << ", radius error " << e.radius << ", iterations "
                << e.iterations << std::endl;
      h.push_back(1. / m);
      force.push_back(e.force);
      pressure.push_back(e.pressure);
      radius.push_back(e.radius);
    }
  // Fit over M = 32 ... 128: at M = 16 the force error is pre-asymptotic
  // (an accidental cancellation makes it small).
  auto tail = [](const std::vector<double> &v) { return std::vector<double>(v.begin() + 1, v.end()); };
  const double force_rate = rate(tail(h), tail(force)), pressure_rate = rate(tail(h), tail(pressure)),
               radius_rate = rate(tail(h), tail(radius));
  std::cout << "rates (M = 32 ... 128): force " << force_rate << ", max pressure "
            << pressure_rate << ", contact radius " << radius_rate << std::endl;
  CHECK_CLOSE(pressure_rate, 2.0, 0.3);
  CHECK(force_rate > 1.7);
  CHECK(radius_rate > 0.8);
  CHECK(force.back() < 1e-4 && pressure.back() < 1e-3 && radius.back() < 1e-2);
  return test::finish();
}
