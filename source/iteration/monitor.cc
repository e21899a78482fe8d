#include <dualcontact/iteration/monitor.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  ConvergenceMonitor::ConvergenceMonitor(const MonitorSettings &settings,
                                         const bool             monotone_scheme)
    : settings(settings)
    , monotone(monotone_scheme)
  {}

  IterationRecord ConvergenceMonitor::start(const unsigned int N, const SurfaceState &state)
  {
    previous_traction.reinit(0);
    previous          = measure(N, state);
    previous_traction = state.traction.values();
    first_change = lowest_level = block_log_sum = 0;
    without_progress                            = 0;
    recent_changes.clear();
    return previous;
  }

  IterationRecord ConvergenceMonitor::measure(const unsigned int N, const SurfaceState &state) const
  {
    const Vector<double> &t = state.traction.values();
    const unsigned int    n = state.traction.n_points();
    IterationRecord       rec{N, 0., 0., 0., state.sets.n_in_contact(), 0., 0.};
    for (unsigned int k = 0; k < n; ++k)
      rec.pressure_norm += std::abs(t[k]); // the normal block comes first
    if (previous_traction.size() == t.size())
      for (unsigned int i = 0; i < t.size(); ++i)
        {
          const double d = std::abs(t[i] - previous_traction[i]);
          // NaN must not hide behind std::max.
          rec.max_change = (std::isnan(d) || d > rec.max_change) ? d : rec.max_change;
          rec.sum_change += d;
        }
    if (previous_traction.size() == t.size())
      rec.rule_measure = rule_measure(rec);
    const bool local = settings.stopping_rule == StoppingRule::local;
    rec.threshold    = settings.tolerance * (!settings.relative_tolerance ? 1. :
                                             local ? t.linfty_norm() : rec.pressure_norm);
    return rec;
  }

  double ConvergenceMonitor::rule_measure(const IterationRecord &rec) const
  {
    switch (settings.stopping_rule)
      {
        case StoppingRule::global_change:
          return rec.sum_change;
        case StoppingRule::global_norm_change:
          return std::abs(rec.pressure_norm - previous.pressure_norm);
        default:
          return rec.max_change;
      }
  }

  std::optional<std::string> ConvergenceMonitor::divergence(const unsigned int     n,
                                                            const IterationRecord &rec)
  {
    if (!std::isfinite(rec.max_change) || !std::isfinite(rec.pressure_norm))
      return "the pressure is not a finite number";
    if (n == 1)
      {
        first_change  = rec.max_change;
        block_log_sum = std::log(std::max(rec.max_change, 1e-300));
        return {};
      }
    if (settings.divergence_factor > 0 && first_change > 0 &&
        rec.max_change > settings.divergence_factor * first_change)
      return "the pressure change grew beyond the divergence factor times its first value";

    // Too large a step need not blow up: the projection can trap the iterate
    // in a cycle (p = 0 <-> p large) whose change never falls. A monotone
    // scheme's change falls below its first value at once when it converges.
    const unsigned int W = settings.oscillation_window;
    if (W == 0)
      return {};
    if (monotone)
      {
        const bool progress = !(rec.max_change >= first_change && first_change > 0);
        without_progress    = progress ? 0 : without_progress + 1;
        if (without_progress >= W)
          return "the pressure change stayed at or above its first value for " +
                 std::to_string(W) + " iterations";
        // A cycle below the first change (the first step can be the largest
        // by far): a converging run's change falls, if slowly; one that has
        // not fallen at all in W iterations repeats itself.
        recent_changes.push_back(rec.max_change);
        if (recent_changes.size() > W)
          {
            const double then = recent_changes.front();
            recent_changes.pop_front();
            if (then > 0 && rec.max_change >= (1 - 1e-9) * then)
              return "the pressure change has not fallen in " + std::to_string(W) +
                     " iterations (the iterate cycles)";
          }
        return {};
      }
    // One with momentum or secants (or any scheme on an unsymmetric operator)
    // rises and falls, in spikes and in cycles that lengthen as the step
    // shrinks: judge the mean of log(change) over each block of W iterations
    // (a geometric mean, which neither a spike up nor one down decides),
    // which must keep setting new lows; the lowest may not lie in the first
    // half of the blocks (nor 4 blocks back). A block clearly below the one
    // before (by 5 % in the geometric mean) is not held against the run: it
    // is falling again after a rise, as Coulomb friction's do when points
    // change between stick and slip (a cycle's blocks do not fall).
    block_log_sum += std::log(std::max(rec.max_change, 1e-300));
    if ((n - 1) % W != 0)
      return {};
    const unsigned int blocks = (n - 1) / W;
    const double       level  = block_log_sum / (blocks == 1 ? W + 1 : W);
    block_log_sum             = 0;
    if (blocks == 1 || level < lowest_level)
      lowest_level = level, without_progress = 0;
    else if (!(level < previous_level + std::log(0.95)))
      ++without_progress;
    previous_level = level;
    const unsigned int window = std::max(4u, blocks / 2);
    if (without_progress >= window)
      return "the mean log change of a block of " + std::to_string(W) +
             " iterations set no new low in the last " + std::to_string(window) + " of " +
             std::to_string(blocks) + " blocks";
    return {};
  }

  bool ConvergenceMonitor::converged(const IterationRecord &rec) const
  {
    // A change of exactly zero is a fixed point, also when the relative
    // threshold is zero (no contact, p = 0).
    return rec.rule_measure < rec.threshold || rec.rule_measure == 0;
  }

  bool ConvergenceMonitor::may_end(const unsigned int n, const IterationRecord &rec) const
  {
    return converged(rec) || n >= settings.max_iterations;
  }

  std::optional<IterationResult> ConvergenceMonitor::judge(const unsigned int     n,
                                                           const IterationRecord &rec,
                                                           const SurfaceState    &state,
                                                           const bool             may_converge)
  {
    IterationResult result;
    result.iterations  = n;
    result.last_change = rec.rule_measure;
    const auto rule    = settings.stopping_rule;
    if (const auto reason = divergence(n, rec))
      {
        // A change that stalls at the round-off of the pressure is no
        // divergence: an absolute tolerance below what doubles resolve at
        // this pressure's scale cannot be met (a depth or a modulus far from 1).
        const double scale = state.traction.values().linfty_norm();
        if (!settings.relative_tolerance && std::isfinite(rec.max_change) &&
            rec.max_change <= 1e-10 * scale && settings.tolerance < 1e-10 * scale)
          {
            std::ostringstream why;
            why << std::setprecision(3) << "the change stalled at " << rec.max_change
                << ", the round-off of pressures up to " << scale << ", above the absolute "
                << "Solver/Tolerance " << settings.tolerance
                << " (use Solver/Tolerance meaning = relative)";
            result.stop_reason = why.str();
            return result;
          }
        result.diverged    = true;
        result.stop_reason = "diverged: " + *reason;
        return result;
      }
    if (may_converge && converged(rec))
      {
        result.converged   = true;
        result.stop_reason = stopping_rule_choices.name(rule);
        return result;
      }
    previous_traction = state.traction.values();
    previous          = rec;
    if (n >= settings.max_iterations)
      {
        result.stop_reason = "iteration cap";
        return result;
      }
    return {};
  }
} // namespace dualcontact
