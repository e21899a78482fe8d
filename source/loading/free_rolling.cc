#include <dualcontact/loading/free_rolling.h>

#include <cmath>

namespace dualcontact
{
  FreeRollingResult
  find_free_rolling_creepage(const double xi0, const double slope_guess,
                             const double force_tolerance, const unsigned int max_updates,
                             const std::function<std::optional<double>(double)> &steady_force)
  {
    FreeRollingResult result;
    double            x0 = xi0, x1 = 0, f0 = 0, f1 = 0;
    bool              bracketed = false;
    double            lo = 0, hi = 0, f_lo = 0, f_hi = 0; // F(lo) > 0 > F(hi)
    int               same_side = 0; // Illinois: which end has stayed put
    for (unsigned int n = 0; n < max_updates; ++n)
      {
        const double xi = n == 0 ? x0 : x1;
        const auto   F  = steady_force(xi);
        ++result.updates;
        if (!F)
          return result;
        result.creepage = xi;
        result.force    = *F;
        if (std::abs(*F) <= force_tolerance)
          {
            result.converged = true;
            return result;
          }
        if (n == 0)
          {
            f0 = *F;
            x1 = x0 - f0 / slope_guess;
            continue;
          }
        f1 = *F;
        // F falls with xi: a positive force means xi is below the root.
        if (!bracketed && (f0 > 0) != (f1 > 0))
          {
            bracketed = true;
            lo = f0 > 0 ? x0 : x1, f_lo = f0 > 0 ? f0 : f1;
            hi = f0 > 0 ? x1 : x0, f_hi = f0 > 0 ? f1 : f0;
          }
        else if (bracketed)
          {
            if (f1 > 0)
              lo = x1, f_lo = f1, same_side = same_side < 0 ? same_side - 1 : -1;
            else
              hi = x1, f_hi = f1, same_side = same_side > 0 ? same_side + 1 : 1;
            // Illinois: halve the weight of the end that stays, so it moves.
            if (same_side <= -2)
              f_hi /= 2;
            if (same_side >= 2)
              f_lo /= 2;
          }
        double next;
        if (bracketed)
          next = lo + f_lo * (hi - lo) / (f_lo - f_hi);
        else if (f1 != f0 && (f1 - f0) / (x1 - x0) < 0)
          next = x1 - f1 * (x1 - x0) / (f1 - f0);
        else // saturated at the friction bound: step on, twice as far, towards the root
          next = x1 + (f1 > 0 ? 2. : -2.) * std::abs(x1 - x0);
        x0 = x1, f0 = f1, x1 = next;
      }
    return result;
  }
} // namespace dualcontact
