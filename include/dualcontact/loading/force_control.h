#pragma once

/**
 * @file
 * @brief Loading by prescribed total force: an outer iteration on the
 * approach delta around any depth-driven solve. The force is monotone in
 * delta and F(0) = 0, so the root is bracketed by [0, delta_hi]; regula falsi
 * (Illinois) on F^{2/3}, which is linear in delta for Hertz contact, finds it.
 */

#include <dualcontact/iteration/monitor.h>

#include <functional>

namespace dualcontact
{
  /** @brief The outcome of one solve at a given depth. */
  struct DepthSolve
  {
    double          force; ///< total normal force, a positive magnitude
    IterationResult iteration;
  };

  struct ForceControlResult
  {
    double          depth = 0;
    double          force = 0;
    bool            converged = false;
    unsigned int    load_steps = 0;
    IterationResult last; ///< the last inner iteration
  };

  /**
   * @brief Find delta with F(delta) = @p target_force to relative tolerance
   * @p tolerance. @p solve is called with increasing load-step numbers and
   * stops the search when its inner iteration does not converge. The steps
   * are numbered from @p first_step (a resumed search goes on counting) up to
   * @p max_steps. With @p near_target the initial depth is the answer of a
   * nearby problem (the force before a tangential or rolling step moved
   * it): the first secant is taken as it is, without the margin that
   * brackets a search from afar.
   */
  ForceControlResult
  find_depth_for_force(double target_force, double tolerance, unsigned int max_steps,
                       double initial_depth,
                       const std::function<DepthSolve(double depth, unsigned int step)> &solve,
                       unsigned int first_step = 1, bool near_target = false);
} // namespace dualcontact
