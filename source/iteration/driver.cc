#include <dualcontact/iteration/driver.h>

namespace dualcontact
{
  IterationResult run_iteration(Formulation &form, Scheme &scheme, ConvergenceMonitor &monitor,
                                const double rho, SurfaceField &x,
                                const IterationObserver &observe,
                                const unsigned int       first_iteration,
                                const EvaluationWanted  &wants_evaluation)
  {
    SurfaceField r;
    form.set_step(rho); // the stick/slip decision asks where the next step goes
    scheme.start(x);
    if (scheme.first_iterate(form, x, r))
      form.accept_residual(x, r);
    else
      form.evaluate(x, r);
    observe(monitor.start(first_iteration, form.state()), form.state());
    for (unsigned int n = 1;; ++n)
      {
        const unsigned int N = first_iteration + n;
        scheme.advance(form, rho, r, x);
        // A residual by linearity carries the inner solves' tolerance summed
        // over the steps since the last evaluation, and a finite body's
        // volume field is not updated: an iterate that may end the run, or
        // whose fields are written, is evaluated.
        bool predicted = scheme.residual_by_linearity(r);
        if (predicted)
          form.accept_residual(x, r);
        else
          form.evaluate(x, r);
        IterationRecord record = monitor.measure(N, form.state());
        if (predicted && !scheme.traits.residual_is_solved &&
            (monitor.may_end(n, record) || (wants_evaluation && wants_evaluation(N))))
          {
            form.evaluate(x, r);
            record    = monitor.measure(N, form.state());
            predicted = false;
          }
        observe(record, form.state());
        if (const auto verdict = monitor.judge(n, record, form.state(), scheme.iterate_may_end()))
          {
            if (predicted && !scheme.traits.residual_is_solved) // diverged: the final state is evaluated too
              form.evaluate(x, r);
            return *verdict;
          }
      }
  }
} // namespace dualcontact
