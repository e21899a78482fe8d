#pragma once

/**
 * @file
 * @brief Free rolling: the longitudinal creepage xi at which the steady
 * longitudinal force F_x vanishes. F_x falls monotonically with xi (friction
 * opposes the slip) and saturates at -f P and +f P for large |xi|, so once a
 * sign change is seen the root is bracketed; before that, secant steps (the
 * first from a guessed slope), and after, regula falsi (Illinois) kept
 * inside the bracket.
 */

#include <functional>
#include <optional>

namespace dualcontact
{
  struct FreeRollingResult
  {
    double       creepage  = 0;
    double       force     = 0; ///< F_x there
    bool         converged = false;
    unsigned int updates   = 0; ///< steady states solved
  };

  /**
   * @brief Find xi with |F_x(xi)| <= @p force_tolerance, starting from
   * @p xi0, the first step from the slope @p slope_guess (dF_x/dxi < 0).
   * @p steady_force returns F_x of the steady state at xi, or nothing when
   * that state could not be reached (the search stops).
   */
  FreeRollingResult
  find_free_rolling_creepage(double xi0, double slope_guess, double force_tolerance,
                             unsigned int max_updates,
                             const std::function<std::optional<double>(double xi)> &steady_force);
} // namespace dualcontact
