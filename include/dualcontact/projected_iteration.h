#pragma once

/**
 * @file
 * @brief The one loop of the paper's Uzawa-type iterations (1.3) and (2.4):
 * x^{N+1} = min(x^N - rho r(x^N), bound), whichever ContactProblem supplies
 * r and the bound. It applies the stopping rule to the contact pressure in
 * both cases, so the tolerance means the same thing for primal and dual.
 */

#include <dualcontact/contact_problem.h>

#include <functional>
#include <string>

namespace dualcontact
{
  /** @brief How the loop runs. */
  struct IterationSettings
  {
    double       step = 1; ///< rho (absolute)
    std::string  stopping_rule = "local"; ///< local | global change | global norm change
    double       tolerance = 1e-6;
    /** false: the rule's measure is compared with tolerance itself; true:
     *  with tolerance times the same measure of the pressure (max |p| for the
     *  local rule, ||p|| for the global ones). */
    bool         relative_tolerance = false;
    unsigned int max_iterations = 1000;
    double       divergence_factor = 1e6;
    /**
     * "first order": (1.3)/(2.4) as they stand, stable for rho < 2/lambda_max;
     * "accelerated": with momentum, stable for rho <= 1/lambda_max.
     */
    std::string  scheme = "first order";
  };

  /** @brief How it ended. */
  struct IterationResult
  {
    bool         converged = false;
    bool         diverged  = false;
    /** "local", "global change", "global norm change", "iteration cap" or "diverged: ...". */
    std::string  stop_reason;
    unsigned int iterations = 0;
    double       last_change = 0; ///< the stopping rule's measure at the end
  };

  /** @brief Per-iteration measures (history.csv). */
  struct IterationRecord
  {
    unsigned int iteration; ///< N; 0 is the initial iterate
    double       pressure_norm; ///< ||p|| = sum |p|
    double       max_change; ///< max |p^N - p^{N-1}| (0 for N = 0)
    double       sum_change; ///< sum |p^N - p^{N-1}|
    unsigned int points_in_contact;
  };

  /** @brief Called after each evaluation with the state at iterate N. */
  using IterationObserver =
    std::function<void(const IterationRecord &, const SurfaceState &)>;

  /**
   * @brief Run the projected iteration from @p x (updated in place).
   * @p first_iteration numbers the records (several runs may continue one
   * history, as the prescribed-force loop does).
   */
  IterationResult run_projected_iteration(ContactProblem &problem, Vector<double> &x,
                                          const IterationSettings &settings,
                                          const IterationObserver &observe,
                                          unsigned int first_iteration = 0);

  /**
   * @brief 2 / lambda_max of the problem's linear part, lambda_max from
   * @p n_steps power iterations (slightly enlarged: power iteration
   * approaches lambda_max from below).
   */
  double stable_step_limit(ContactProblem &problem, unsigned int n_steps = 30);
} // namespace dualcontact
