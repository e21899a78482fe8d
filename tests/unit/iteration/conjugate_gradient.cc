// Projected conjugate gradients (Polonsky-Keer) on the half-space: the same
// pressure as the first-order scheme, primal and dual, for a sphere and a
// flat punch, in under a third of the iterations, and for the primal form
// under a third of the applications of [B] (two per iteration, against the
// first-order run's one plus those of its step estimate); no step estimate is
// made.

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;
using test::HalfSpaceProblem;

int main()
{
  for (const std::string shape : {"sphere", "flat punch"})
    for (const Algorithm algorithm : {Algorithm::primal, Algorithm::dual})
      {
        HalfSpaceProblem s(32, shape, Condition::normal_gap);
        auto             form  = s.form(algorithm);
        const auto       plain = test::solve(*form);
        // Applications of [B]: the dual's stiffness takes an inner CG of them.
        const unsigned plain_applications = s.body->n_applications;
        const unsigned applied_before     = s.body->n_applications;
        auto             scheme         = scheme_registry().create("conjugate gradient");
        CHECK(!scheme->traits.uses_step && !scheme->traits.handles_friction);
        ConvergenceMonitor monitor(test::tight_settings(), scheme->traits.monotone);
        SurfaceField       x;
        form->initial_iterate(1., x);
        const auto r = run_iteration(*form, *scheme, monitor, 0., x,
                                     [](const IterationRecord &, const SurfaceState &) {});
        const unsigned applications = s.body->n_applications - applied_before;
        Vector<double> diff         = form->state().normal_traction();
        diff -= plain.pressure;
        std::cout << shape << ", " << algorithm_choices.name(algorithm) << ": first order "
                  << plain.result.iterations << " iterations, conjugate gradient " << r.iterations
                  << " (" << applications << " applications of [B] against " << plain_applications
                  << "), max difference " << diff.linfty_norm()
                  << std::endl;
        CHECK(r.converged);
        CHECK(diff.linfty_norm() < 1e-6 * plain.pressure.linfty_norm());
        CHECK(3 * r.iterations < plain.result.iterations);
        // The half-space dual applies its stiffness by an inner CG on [B],
        // from zero for each new direction: fewer applications still, not a third.
        CHECK((algorithm == Algorithm::primal ? 3 : 1) * applications < plain_applications);
      }
  return test::finish();
}
