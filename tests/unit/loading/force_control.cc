// Prescribed force: the outer iteration reaches the target, and for a
// paraboloid the depth it finds is Hertz's to within the discretisation.

#include <dualcontact/loading/force_control.h>
#include <dualcontact/postprocess/closed_forms.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

int main()
{
  const double           G = 1, nu = 0.3, R = 1, target = 0.2;
  test::HalfSpaceProblem s(32, "paraboloid", Condition::normal_gap);
  auto                   primal = s.form(Algorithm::primal);
  auto                   scheme = scheme_registry().create("first order");
  const double           rho    = 0.9 * stable_step_limit(*primal);
  SurfaceField           x;
  primal->initial_iterate(1., x);
  auto at = [&](const double d, unsigned) {
    primal->set_gap(make_contact_constraint(s.points, *s.stamp, d, Condition::normal_gap).gap);
    ConvergenceMonitor    monitor(test::tight_settings(), scheme->traits.monotone);
    const IterationResult r =
      run_iteration(*primal, *scheme, monitor, rho, x, [](const IterationRecord &, const SurfaceState &) {});
    return DepthSolve{-primal->state().normal_traction().mean_value() * s.grid.side() * s.grid.side(), r};
  };
  const ForceControlResult f = find_depth_for_force(target, 1e-6, 50, 0.01, at);
  const auto hertz = ClosedForms::hertz_from_force(R, target, ClosedForms::contact_modulus(G, nu));
  std::cout << "force control: " << f.load_steps << " load steps, depth " << f.depth << " (Hertz "
            << hertz.depth << ")" << std::endl;
  CHECK(f.converged);
  CHECK_CLOSE(f.force, target, 1e-6 * target);
  CHECK_CLOSE(f.depth, hertz.depth, 0.01 * hertz.depth);
  CHECK(f.load_steps < 15);
  return test::finish();
}
