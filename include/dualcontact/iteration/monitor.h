#pragma once

/**
 * @file
 * @brief The convergence monitor: measures each iterate (history.csv), applies
 * the stopping rule, and the divergence checks, each switchable
 * (iteration/parameters.h). It looks at the normal traction p in every form,
 * so the tolerance means the same for primal and dual.
 */

#include <dualcontact/contact/surface_state.h>
#include <dualcontact/iteration/parameters.h>

#include <deque>
#include <optional>
#include <string>

namespace dualcontact
{
  /** @brief How a run ended. */
  struct IterationResult
  {
    bool         converged = false;
    bool         diverged  = false;
    /** "local", "global change", "global norm change", "iteration cap" or "diverged: ...". */
    std::string  stop_reason;
    unsigned int iterations  = 0;
    double       last_change = 0; ///< the stopping rule's measure at the end
  };

  /** @brief Per-iteration measures (history.csv). */
  struct IterationRecord
  {
    unsigned int iteration; ///< N; 0 is the initial iterate
    double       pressure_norm; ///< ||p|| = sum |p|
    double       max_change; ///< max |p^N - p^{N-1}| over points and components (0 for N = 0)
    double       sum_change; ///< sum |p^N - p^{N-1}|
    unsigned int points_in_contact;
    double       rule_measure; ///< what the stopping rule compares (0 for N = first)
    double       threshold; ///< what it is compared with: eps, or eps times the pressure's scale
  };

  class ConvergenceMonitor
  {
  public:
    /** @p monotone_scheme: see Scheme::monotone(), the oscillation check depends on it. */
    ConvergenceMonitor(const MonitorSettings &settings, bool monotone_scheme);

    /** @brief Begin a run at iterate @p N (numbered on across load steps): its record. */
    IterationRecord start(unsigned int N, const SurfaceState &state);

    /** @brief The record of iterate @p N, its change taken against the last one kept. */
    IterationRecord measure(unsigned int N, const SurfaceState &state) const;

    /**
     * @brief After @p n steps of this run, with the record just measured: how
     * the run ends, or nothing to go on. With @p may_converge false (an
     * iterate solved loosely, Scheme::iterate_may_end) a small change does
     * not end the run.
     */
    std::optional<IterationResult> judge(unsigned int n, const IterationRecord &record,
                                         const SurfaceState &state, bool may_converge = true);

    /**
     * @brief Whether judge() would end the run on @p record by convergence
     * or the iteration cap (not asking about divergence): the driver makes
     * sure such an iterate's residual was evaluated, not predicted.
     */
    bool may_end(unsigned int n, const IterationRecord &record) const;

  private:
    const MonitorSettings settings;
    const bool            monotone;
    Vector<double>        previous_traction;
    IterationRecord       previous{};
    double                first_change = 0, lowest_level = 0, previous_level = 0, block_log_sum = 0;
    std::deque<double>    recent_changes; ///< the last W changes (monotone schemes)
    unsigned int          without_progress = 0;

    double                     rule_measure(const IterationRecord &record) const;
    bool                       converged(const IterationRecord &record) const;
    std::optional<std::string> divergence(unsigned int n, const IterationRecord &record);
  };
} // namespace dualcontact
