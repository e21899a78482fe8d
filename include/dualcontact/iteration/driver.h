#pragma once

/**
 * @file
 * @brief The one loop of the paper's Uzawa-type iterations (1.3) and (2.4):
 * the scheme steps, the form evaluates, the monitor judges. Primal and dual,
 * on either engine, with any scheme and law, run through it.
 */

#include <dualcontact/iteration/monitor.h>
#include <dualcontact/iteration/scheme.h>

#include <functional>

namespace dualcontact
{
  /** @brief Called after each evaluation with the state at iterate N. */
  using IterationObserver = std::function<void(const IterationRecord &, const SurfaceState &)>;

  /**
   * @brief Whether iterate N must be evaluated (its volume fields are
   * written), even where the scheme knows its residual by linearity.
   */
  using EvaluationWanted = std::function<bool(unsigned int)>;

  /**
   * @brief Iterate from @p x (updated in place) with step @p rho.
   * @p first_iteration numbers the records (several runs may continue one
   * history, as the prescribed-force loop does). The iterate a run ends
   * on is always evaluated (Scheme::residual_by_linearity), or solved for
   * by the scheme itself (Scheme::residual_is_solved: the active-set step).
   */
  IterationResult run_iteration(Formulation &form, Scheme &scheme, ConvergenceMonitor &monitor,
                                double rho, SurfaceField &x, const IterationObserver &observe,
                                unsigned int first_iteration = 0,
                                const EvaluationWanted &wants_evaluation = {});
} // namespace dualcontact
