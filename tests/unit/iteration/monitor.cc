// The convergence monitor's divergence checks, each on its own: too large a
// first-order step is caught (a cycle the projection traps it in, or growth),
// a small stable accelerated step whose change grows while its momentum
// builds is not (it was reported as diverged before the checks knew which
// schemes are monotone), too large an accelerated step is, and each check
// can be switched off; the same for the Anderson scheme.

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;
using test::HalfSpaceProblem;

int main()
{
  // First order at twice its limit: divergence, well before the cap.
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal = s.form(Algorithm::primal);
    const auto       r      = test::solve(*primal, test::tight_settings(), "first order", 2.0);
    std::cout << "first order, 2 x limit: " << r.result.stop_reason << " after "
              << r.result.iterations << std::endl;
    CHECK(r.result.diverged && !r.result.converged);
    CHECK(r.result.iterations < 100);
  }

  // The accelerated scheme at 1 % of its limit converges: its change grows
  // for dozens of steps before the momentum restarts.
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal   = s.form(Algorithm::primal);
    MonitorSettings  settings = test::tight_settings();
    settings.tolerance        = 1e-6;
    const auto r = test::solve(*primal, settings, "accelerated", 0.01);
    std::cout << "accelerated, 0.01 x limit: " << r.result.stop_reason << " after "
              << r.result.iterations << std::endl;
    CHECK(r.result.converged && !r.result.diverged);
    // The same run under the monotone scheme's rule is what misfired.
    auto                     scheme = scheme_registry().create("accelerated");
    ConvergenceMonitor       strict(settings, /*monotone_scheme=*/true);
    SurfaceField             x;
    primal->initial_iterate(1., x);
    const double rho = 0.01 * scheme->traits.stable_step_factor * stable_step_limit(*primal);
    const auto   misread =
      run_iteration(*primal, *scheme, strict, rho, x, [](const IterationRecord &, const SurfaceState &) {});
    CHECK(misread.diverged);
  }

  // The accelerated scheme at three times its limit is caught too.
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal = s.form(Algorithm::primal);
    const auto       r      = test::solve(*primal, test::tight_settings(), "accelerated", 3.0);
    std::cout << "accelerated, 3 x limit: " << r.result.stop_reason << " after "
              << r.result.iterations << std::endl;
    CHECK(r.result.diverged);
    CHECK(r.result.iterations < 500);
  }

  // Anderson's secants: converges at its default step, caught at three
  // times the limit by the block rule.
  for (const double fraction : {0.9, 3.0})
    {
      HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
      auto             primal = s.form(Algorithm::primal);
      const auto       r      = test::solve(*primal, test::tight_settings(), "anderson", fraction);
      std::cout << "anderson, " << fraction << " x limit: " << r.result.stop_reason << " after "
                << r.result.iterations << std::endl;
      CHECK(fraction < 1 ? r.result.converged : r.result.diverged);
      CHECK(r.result.iterations < 500);
    }

  // Switched off, the oscillation check lets the cycle run to the cap; the
  // growth check alone does not see a bounded cycle.
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal   = s.form(Algorithm::primal);
    MonitorSettings  settings = test::tight_settings();
    settings.oscillation_window = 0;
    settings.max_iterations     = 300;
    const auto r = test::solve(*primal, settings, "first order", 2.0);
    std::cout << "no oscillation check: " << r.result.stop_reason << std::endl;
    CHECK(!r.result.converged);
    CHECK(r.result.diverged == (r.result.stop_reason.find("grew beyond") != std::string::npos));
    settings.divergence_factor = 0;
    const auto unchecked = test::solve(*primal, settings, "first order", 2.0);
    CHECK(unchecked.result.stop_reason == "iteration cap");
    CHECK(unchecked.result.iterations == 300);
  }
  return test::finish();
}
