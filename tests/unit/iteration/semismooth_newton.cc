// The semismooth Newton step for friction (doc/theory.md section 11), for
// Coulomb's disc (radius f p) and Tresca's (radius g):
//  - the sets from y = t - c r: separated, stick, slip, with a slip point's
//    direction n = y_T / |y_T| and coefficient (1 - kappa)/(kappa c);
//  - the linearisation the slip rows rest on, against the law's own
//    projection by finite differences: d(n . P_T)/d y_N = -f (0 for
//    Tresca) and d(m . P_T)/d(m . y_T) = kappa;
//  - the answer is a fixed point: a Newton step from the converged answer
//    of the first-order scheme (Cattaneo-Mindlin at nu = 0.3, coupled, with
//    stick and slip points) returns it;
//  - from the primal x^0, the scheme reaches that answer in at most 15
//    steps, where first order takes hundreds.

#include <dualcontact/iteration/newton_system.h>

#include "../check.h"
#include "../halfspace_problem.h"

#include <cmath>

using namespace dualcontact;

namespace
{
  const double f = 0.3, c = 0.01;

  void check_sets()
  {
    // Point 0 pulled off (y_N > 0), 1 inside the disc, 2 beyond it.
    SurfaceField t(3, 3), r(3, 3);
    t(0, 0) = -0.1, r(0, 0) = -20; // y_N = -0.1 + 0.2 > 0
    t(1, 0) = -1, t(1, 1) = 0.1;   // |y_T| = 0.1 < f = 0.3
    t(2, 0) = -1, t(2, 1) = 0.3, r(2, 1) = -10, r(2, 2) = -20; // y_T = (0.4, 0.2)
    const NewtonSets sets = NewtonSets::from_iterate(t, r, c, FrictionBound{0., f});
    CHECK(sets.status[0] == PointStatus::separated);
    CHECK(sets.status[1] == PointStatus::stick);
    CHECK(sets.status[2] == PointStatus::slip);
    const double length = std::hypot(0.4, 0.2), kappa = f * 1. / length;
    CHECK(std::abs(sets.direction[2][0] - 0.4 / length) < 1e-14);
    CHECK(std::abs(sets.direction[2][1] - 0.2 / length) < 1e-14);
    CHECK(std::abs(sets.rotation[2] - (1 - kappa) / (kappa * c)) < 1e-10 * sets.rotation[2]);
  }

  void check_linearisation(const ContactLaw &law)
  {
    const FrictionBound bound = law.friction_bound();
    const double y_normal = -1, y1 = 0.4, y2 = 0.2, length = std::hypot(y1, y2);
    const double n[2] = {y1 / length, y2 / length}, m[2] = {-n[1], n[0]};
    const auto   projected = [&](const double normal, const double along_m) {
      SurfaceField y(1, 3);
      y(0, 0) = normal, y(0, 1) = y1 + along_m * m[0], y(0, 2) = y2 + along_m * m[1];
      law.project(y, Vector<double>(1));
      return std::array<double, 2>{{n[0] * y(0, 1) + n[1] * y(0, 2), m[0] * y(0, 1) + m[1] * y(0, 2)}};
    };
    const double e = 1e-6;
    const double dn_dnormal =
      (projected(y_normal + e, 0)[0] - projected(y_normal - e, 0)[0]) / (2 * e);
    const double dm_dm = (projected(y_normal, e)[1] - projected(y_normal, -e)[1]) / (2 * e);
    const double kappa = bound.at(-y_normal) / length;
    std::cout << "d(n.P_T)/dy_N " << dn_dnormal << " (-f " << -bound.slope << "), d(m.P_T)/d(m.y_T) "
              << dm_dm << " (kappa " << kappa << ")" << std::endl;
    CHECK(kappa < 1); // the point slips
    CHECK(std::abs(dn_dnormal + bound.slope) < 1e-8);
    CHECK(std::abs(dm_dm - kappa) < 1e-8);
  }

  /** Cattaneo-Mindlin's tangential step at nu = 0.3 on a 32 x 32 grid, by @p scheme_name. */
  std::pair<SurfaceField, unsigned> solve(const std::string &scheme_name, Formulation &form,
                                          const ContactConstraint &constraint)
  {
    auto         scheme = scheme_registry().create(scheme_name);
    const double rho    = scheme->traits.uses_step ? 0.9 * stable_step_limit(form) : 0.;
    SurfaceField x, target(constraint.gap.size(), 3);
    form.initial_iterate(1., x);
    for (unsigned k = 0; k < target.n_points(); ++k)
      target(k, 1) = 0.004; // t1 = e1 for c = -e3
    form.set_tangential_target(target);
    // The oscillation check off: under Tresca's law an edge point's
    // tangential traction jumps by g as its pressure reaches zero, while
    // the pressure still converges.
    MonitorSettings settings    = test::tight_settings();
    settings.oscillation_window = 0;
    ConvergenceMonitor monitor(settings, scheme->traits.monotone);
    const auto         result =
      run_iteration(form, *scheme, monitor, rho, x, [](const IterationRecord &, const SurfaceState &) {});
    if (!result.converged)
      std::cout << scheme_name << " stopped: " << result.stop_reason << std::endl;
    CHECK(result.converged);
    return {x, result.iterations};
  }
  /** Cattaneo-Mindlin by first order and by Newton under @p law: the same answer. */
  void check_law(const std::string &name, const ContactLaw &law, HalfSpaceOperator &body,
                 const ContactConstraint &constraint)
  {
    std::cout << "--- " << name << std::endl;
    check_linearisation(law);
    auto form = make_formulation(Algorithm::primal, body, law, constraint.gap);

    const auto [reference, first_order_steps] = solve("first order", *form, constraint);
    unsigned stick = form->state().sets.stick.n_elements(), slip = form->state().sets.slip.n_elements();
    std::cout << "first order: " << first_order_steps << " iterations, " << stick << " stick, " << slip
              << " slip" << std::endl;
    CHECK(stick > 0 && slip > 0);

    // A Newton step from the answer returns it.
    SurfaceField r, t = reference;
    form->evaluate(t, r);
    NewtonSystem system(*form, NewtonSets::from_iterate(t, r, c / 1.5, law.friction_bound()), c / 1.5);
    system.solve(t, r, 1e-12, false);
    double moved = 0;
    for (unsigned i = 0; i < t.values().size(); ++i)
      moved = std::max(moved, std::abs(t.values()[i] - reference.values()[i]));
    const double scale = reference.values().linfty_norm();
    std::cout << "a Newton step from the answer moves it by " << moved / scale << " of its largest value"
              << std::endl;
    CHECK(moved < 1e-6 * scale);

    const auto [newton, newton_steps] = solve("semismooth newton", *form, constraint);
    double differs = 0;
    for (unsigned i = 0; i < newton.values().size(); ++i)
      differs = std::max(differs, std::abs(newton.values()[i] - reference.values()[i]));
    std::cout << "semismooth newton: " << newton_steps << " iterations, differs by " << differs / scale
              << std::endl;
    CHECK(newton_steps <= 15);
    CHECK(differs < 1e-6 * scale);
  }
} // namespace

int main()
{
  check_sets();

  const SurfaceGrid     grid(1.0, 32);
  const auto            stamp = make_stamp(StampParameters{"paraboloid", 1.});
  std::vector<Point<2>> points;
  for (unsigned k = 0; k < grid.n_cells(); ++k)
    points.push_back(grid.centre(k));
  const auto        constraint = make_contact_constraint(points, *stamp, 0.09, Condition::normal_gap);
  HalfSpaceOperator body(grid, SurfacePair{1., 0.3}, constraint, 3, true);
  check_law("coulomb", *test::coulomb(f), body, constraint);
  // Tresca's bound does not vanish as the pressure does, so it is tried
  // where the tangential traction moves no point out of contact (nu = 0.5);
  // g = 0.03: about a third of the points slip.
  HalfSpaceOperator uncoupled(grid, SurfacePair{1., 0.5}, constraint, 3, true);
  check_law("tresca", *test::tresca(0.03), uncoupled, constraint);
  return test::finish();
}
