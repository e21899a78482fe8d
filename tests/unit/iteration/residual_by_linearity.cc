// Conjugate gradients skip the driver's evaluation where the new residual is
// r + tau A d (the step neither cut by the bound nor joined by freed points).
// On the half-space, primal and dual, plain and preconditioned, against the
// same run with every iterate evaluated:
//  - the same iterations and pressure (to the dual's inner tolerance),
//  - at least a quarter fewer applications of [B] (primal),
//  - the iterate the run ends on is evaluated: evaluating it again gives
//    the state bit for bit (primal, whose FFT compliance repeats exactly),
//  - so is an iterate the caller asks for (its fields are written).

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;
using test::HalfSpaceProblem;

namespace
{
  struct Run
  {
    IterationResult result;
    SurfaceState    state;
    SurfaceField    iterate, asked_iterate;
    SurfaceState    asked_state;
    unsigned int    applications;
  };

  const unsigned int asked = 4; ///< the iterate whose fields a caller wants

  Run run(HalfSpaceProblem &s, Formulation &form, const std::string &scheme_name,
          const bool evaluate_all)
  {
    auto               scheme = scheme_registry().create(scheme_name);
    ConvergenceMonitor monitor(test::tight_settings(), scheme->traits.monotone);
    Run                out;
    form.initial_iterate(1., out.iterate);
    const unsigned before = s.body->n_applications;
    out.result            = run_iteration(
      form, *scheme, monitor, 0., out.iterate,
      [&](const IterationRecord &rec, const SurfaceState &state) {
        if (rec.iteration == asked)
          out.asked_state = state;
      },
      0, [&](const unsigned N) { return evaluate_all || N == asked; });
    out.applications = s.body->n_applications - before;
    out.state        = form.state();
    return out;
  }

  bool same(const SurfaceState &a, const SurfaceState &b)
  {
    return a.traction.values() == b.traction.values() &&
           a.displacement.values() == b.displacement.values();
  }
} // namespace

int main()
{
  for (const std::string scheme : {"conjugate gradient", "preconditioned conjugate gradient"})
    for (const Algorithm algorithm : {Algorithm::primal, Algorithm::dual})
      {
        HalfSpaceProblem s(32, "sphere", Condition::normal_gap, 0.1627, 1, 0.3, true);
        auto             form      = s.form(algorithm);
        const Run        evaluated = run(s, *form, scheme, true);
        const Run        linear    = run(s, *form, scheme, false);
        Vector<double>   diff      = linear.state.normal_traction();
        diff -= evaluated.state.normal_traction();
        const double scale = evaluated.state.normal_traction().linfty_norm();
        std::cout << scheme << ", " << algorithm_choices.name(algorithm) << ": "
                  << linear.result.iterations << " iterations, " << linear.applications
                  << " applications against " << evaluated.result.iterations << " and "
                  << evaluated.applications << " evaluating every iterate; max pressure difference "
                  << diff.linfty_norm() / scale << " relative" << std::endl;
        CHECK(linear.result.converged && evaluated.result.converged);
        CHECK(linear.result.iterations == evaluated.result.iterations);
        CHECK(diff.linfty_norm() < (algorithm == Algorithm::primal ? 1e-12 : 1e-8) * scale);
        // The primal's evaluation is one application of [B]; the dual's
        // stiffness an inner CG of them, warm-started and cheap next to the
        // line minimum's from zero, so there the saving is not in [B]'s
        // count (on a finite body each stiffness is one elastic solve:
        // cli/fem_preconditioned_dual_two_ranks counts those).
        if (algorithm == Algorithm::primal)
          CHECK(4 * linear.applications <= 3 * evaluated.applications);

        // The final state is an evaluated one. The primal's compliance is
        // exact (FFT), so an evaluation repeats bit for bit; the dual's
        // stiffness is an inner CG from a warm start, equal to its tolerance
        // only, as a residual by linearity is (the driver is the same).
        if (algorithm == Algorithm::dual)
          continue;
        SurfaceField r;
        form->evaluate(linear.iterate, r);
        CHECK(same(form->state(), linear.state));
        // And so is the one asked for: its iterate is its traction (primal)
        // or its displacement (dual).
        const SurfaceField &x4 = algorithm == Algorithm::primal ? linear.asked_state.traction :
                                                                  linear.asked_state.displacement;
        form->evaluate(x4, r);
        CHECK(same(form->state(), linear.asked_state));
      }
  return test::finish();
}
