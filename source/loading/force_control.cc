#include <dualcontact/loading/force_control.h>

#include <cmath>

namespace dualcontact
{
  ForceControlResult
  find_depth_for_force(const double target, const double tolerance,
                       const unsigned int max_steps, const double initial_depth,
                       const std::function<DepthSolve(double, unsigned int)> &solve,
                       const unsigned int first_step, const bool near_target)
  {
    ForceControlResult result;
    const double       s_target = std::pow(target, 2. / 3.);
    auto               s_of     = [](const double force) { return std::pow(force, 2. / 3.); };

    // Bracket: the lower end is delta = 0 (no force), unless a try lands lower.
    double lo = 0, s_lo = -s_target, hi = -1, s_hi = 0;
    double depth = initial_depth > 0 ? initial_depth : 1e-3;
    int    side  = 0; // Illinois: which end was kept last time

    for (unsigned int step = first_step; step <= max_steps; ++step)
      {
        const DepthSolve outcome = solve(depth, step);
        result.load_steps        = step;
        result.depth             = depth;
        result.force             = outcome.force;
        result.last              = outcome.iteration;
        if (!outcome.iteration.converged)
          return result;
        if (std::abs(outcome.force - target) <= tolerance * target)
          {
            result.converged = true;
            return result;
          }

        const double s = s_of(outcome.force) - s_target;
        if (s < 0)
          {
            lo = depth, s_lo = s;
            if (side == -1)
              s_hi *= 0.5;
            side = -1;
          }
        else
          {
            hi = depth, s_hi = s;
            if (side == 1)
              s_lo *= 0.5;
            side = 1;
          }

        if (hi < 0)
          {
            // No upper bracket yet: extrapolate the secant through (0, -s_target),
            // from afar with a margin and at least doubling, from near the
            // target straight to where it points.
            const double slope = (s - (-s_target)) / depth;
            if (slope <= 0)
              depth *= 2;
            else
              depth = near_target ? s_target / slope : std::max(2 * depth, 1.2 * s_target / slope);
          }
        else
          depth = lo - s_lo * (hi - lo) / (s_hi - s_lo);
      }
    return result;
  }
} // namespace dualcontact
