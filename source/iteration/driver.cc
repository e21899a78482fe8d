#include <dualcontact/iteration/driver.h>

namespace dualcontact
{
  IterationResult run_iteration(Formulation &form, Scheme &scheme, ConvergenceMonitor &monitor,
                                const double rho, SurfaceField &x,
                                const IterationObserver &observe,
                                const unsigned int       first_iteration)
  {
    SurfaceField r;
    form.evaluate(x, r);
    observe(monitor.start(first_iteration, form.state()), form.state());
    scheme.start(x);
    for (unsigned int n = 1;; ++n)
      {
        scheme.advance(form, rho, r, x);
        form.evaluate(x, r);
        const IterationRecord record = monitor.measure(first_iteration + n, form.state());
        observe(record, form.state());
        if (const auto verdict = monitor.judge(n, record, form.state()))
          return *verdict;
      }
  }
} // namespace dualcontact
