// Cattaneo-Mindlin on the half-space with the Coulomb law: a rigid paraboloid
// pressed in, then shifted sideways, at nu = 0.5 where the normal and
// tangential problems do not couple (doc/theory.md section 4). Checked
// against Mindlin's closed forms:
//  - the stick radius c = a (1 - Q/(fP))^(1/3), to a cell, on three grids,
//    with its error falling as the grid is refined;
//  - the tangential force the shift gives, from Mindlin's compliance
//    delta_T = 3 f P (2 - nu) / (16 G a) [1 - (1 - Q/(fP))^(2/3)];
//  - the traction q(r) = 3 f P / (2 pi a^3) [sqrt(a^2 - r^2) - sqrt(c^2 - r^2)]
//    inside the stick zone.
// And the limits: f = 0 gives the frictionless pressure and no tangential
// traction; a very large f gives full stick, every point in contact moving
// with the stamp.

#include <dualcontact/postprocess/closed_forms.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

namespace
{
  const double G = 1, nu = 0.5, R = 1, depth = 0.09, shift = 0.01;

  struct Outcome
  {
    SurfaceState state;
    double       h, P = 0, Q = 0, stick_area = 0, contact_area = 0;
  };

  /** Normal load, then the shift in one step; the run_scene sequence. */
  Outcome solve(const unsigned m, const ContactLaw &law)
  {
    const SurfaceGrid grid(1.0, m);
    const auto        stamp = make_stamp(StampParameters{"paraboloid", R});
    std::vector<Point<2>> points;
    for (unsigned k = 0; k < grid.n_cells(); ++k)
      points.push_back(grid.centre(k));
    const auto        c = make_contact_constraint(points, *stamp, depth, Condition::normal_gap);
    HalfSpaceOperator body(grid, SurfacePair{G, nu}, c, 3, true);
    auto              form   = make_formulation(Algorithm::primal, body, law, c.gap);
    auto              scheme = scheme_registry().create("first order");
    const double      rho    = 0.9 * stable_step_limit(*form);
    SurfaceField      x;
    form->initial_iterate(1., x);
    for (const double s : {0., shift})
      {
        SurfaceField target = form->state().displacement;
        if (s == 0)
          target.reinit(grid.n_cells(), 3);
        for (unsigned k = 0; k < target.n_points(); ++k)
          target(k, 1) += s; // t1 = e1 for c = -e3
        form->set_tangential_target(target);
        ConvergenceMonitor monitor(test::tight_settings(), true);
        const auto         r =
          run_iteration(*form, *scheme, monitor, rho, x, [](const IterationRecord &, const SurfaceState &) {});
        CHECK(r.converged);
      }
    Outcome out{form->state(), grid.cell_size()};
    for (unsigned k = 0; k < grid.n_cells(); ++k)
      {
        const double area = grid.cell_area();
        out.P -= area * out.state.traction(k, 0);
        out.Q += area * out.state.traction(k, 1);
        out.stick_area += out.state.sets.stick.is_element(k) ? area : 0.;
        out.contact_area += out.state.sets.in_contact(k) ? area : 0.;
      }
    return out;
  }
} // namespace

int main()
{
  const double f   = 0.2;
  const auto   law = test::coulomb(f);
  std::vector<double> errors;
  for (const unsigned m : {32u, 64u, 128u})
    {
      const Outcome o     = solve(m, *law);
      const double  ratio = o.Q / (f * o.P);
      const double  a = std::sqrt(o.contact_area / M_PI), c = std::sqrt(o.stick_area / M_PI);
      const double  c_cm  = a * std::cbrt(1 - ratio);
      // Mindlin's compliance, solved for Q/(fP) at the shift applied.
      const double delta_full = 3 * f * o.P * (2 - nu) / (16 * G * a);
      const double ratio_cm   = 1 - std::pow(1 - shift / delta_full, 1.5);
      std::cout << "M = " << m << ": Q/(fP) " << ratio << " (Mindlin " << ratio_cm
                << "), stick radius " << c << " (Cattaneo-Mindlin " << c_cm << "), h " << o.h
                << std::endl;
      CHECK(std::abs(c - c_cm) < o.h);
      CHECK(std::abs(ratio / ratio_cm - 1) < 0.02);
      errors.push_back(std::abs(c - c_cm) + 1e-3 * o.h);
      if (m == 128)
        {
          // The traction inside the stick zone, away from its edge.
          const SurfaceGrid grid(1.0, m);
          double            worst = 0, scale = 3 * f * o.P / (2 * M_PI * a * a * a);
          for (unsigned k = 0; k < grid.n_cells(); ++k)
            {
              const double r = grid.centre(k).norm();
              if (r > 0.8 * c)
                continue;
              const double q = scale * (std::sqrt(a * a - r * r) - std::sqrt(c * c - r * r));
              worst = std::max(worst, std::abs(o.state.traction(k, 1) - q) / (f * 0.763944));
            }
          std::cout << "  stick-zone traction against Mindlin's: worst " << worst
                    << " of f p0" << std::endl;
          CHECK(worst < 0.02);
        }
    }
  CHECK(errors.back() < errors.front());

  // f = 0: the frictionless answer, no tangential traction.
  {
    const auto    none = test::coulomb(0.);
    const Outcome o    = solve(32, *none);
    test::HalfSpaceProblem plain(32, "paraboloid", Condition::normal_gap, depth, G, nu);
    auto                   form = plain.form(Algorithm::primal);
    const auto             reference = test::solve(*form);
    Vector<double>         diff      = o.state.normal_traction();
    diff -= reference.pressure;
    std::cout << "f = 0: max |p - p_frictionless| = " << diff.linfty_norm() << std::endl;
    CHECK(diff.linfty_norm() < 1e-7 * reference.pressure.linfty_norm());
    CHECK(o.state.traction.component(1).linfty_norm() == 0);
    CHECK(o.stick_area == 0);
  }
  // A very large f: everything in contact sticks and moves with the stamp.
  {
    const auto    glue = test::coulomb(1e3);
    const Outcome o    = solve(32, *glue);
    double        worst = 0;
    for (unsigned k = 0; k < o.state.traction.n_points(); ++k)
      if (o.state.sets.in_contact(k))
        worst = std::max(worst, std::abs(o.state.displacement(k, 1) - shift));
    std::cout << "f = 1e3: slip points " << o.state.sets.slip.n_elements()
              << ", max |u_t - shift| in contact " << worst << std::endl;
    CHECK(o.state.sets.slip.n_elements() == 0);
    CHECK(o.stick_area == o.contact_area);
    CHECK(worst < 1e-6 * shift);
  }
  return test::finish();
}
