#include <dualcontact/projected_iteration.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  namespace
  {
    IterationRecord measure(const unsigned int N, const SurfaceState &state,
                            const Vector<double> *previous_pressure)
    {
      IterationRecord rec{N, state.pressure.l1_norm(), 0., 0., 0};
      for (unsigned int k = 0; k < state.contact.size(); ++k)
        rec.points_in_contact += (state.contact[k] > 0.5);
      if (previous_pressure)
        for (unsigned int k = 0; k < state.pressure.size(); ++k)
          {
            const double d = std::abs(state.pressure[k] - (*previous_pressure)[k]);
            // NaN must not hide behind std::max.
            rec.max_change = (std::isnan(d) || d > rec.max_change) ? d : rec.max_change;
            rec.sum_change += d;
          }
      return rec;
    }
  } // namespace

  IterationResult run_projected_iteration(ContactProblem &problem, Vector<double> &x,
                                          const IterationSettings &settings,
                                          const IterationObserver &observe,
                                          const unsigned int first_iteration)
  {
    IterationResult result;
    Vector<double>  r(x.size());
    problem.evaluate(x, r);
    Vector<double>  previous_pressure = problem.state().pressure;
    IterationRecord previous          = measure(first_iteration, problem.state(), nullptr);
    observe(previous, problem.state());

    double             first_change         = 0;
    unsigned int       unchanged_or_growing = 0;
    const unsigned int oscillation_window   = 25;
    // The accelerated scheme (the paper's Section 3: a second-order
    // "differential equation" for p, discretised) takes the projected step
    // from an extrapolation x of the last two steps (Nesterov's momentum).
    // The momentum is dropped when a step goes uphill (O'Donoghue-Candes)
    // and when the steps start to shrink (Su-Boyd-Candes): the uphill test
    // alone almost never fires here, and Nesterov without restarts loses the
    // linear rate of a strongly convex problem (a flat punch then needed more
    // iterations than the first-order scheme). The shrink test waits for the
    // momentum to build up first; 50 steps did best in a one-off trial of
    // 1..80 on the half-space grids M = 16..512 (the resulting iteration
    // counts are in doc/benchmark_halfspace.md, made by make benchmark).
    const bool         accelerated = settings.scheme == "accelerated";
    const unsigned int momentum_build_up = 50;
    Vector<double>     step_point = x, previous_step_point = x;
    unsigned int       momentum_age = 0;
    double             previous_speed = 0;
    for (unsigned int n = 1; n <= settings.max_iterations; ++n)
      {
        const Vector<double> &bound = problem.bound();
        for (unsigned int k = 0; k < x.size(); ++k)
          step_point[k] = std::min(x[k] - settings.step * r[k], bound[k]);
        if (accelerated)
          {
            double uphill = 0, speed = 0;
            for (unsigned int k = 0; k < x.size(); ++k)
              {
                const double step_k = step_point[k] - previous_step_point[k];
                uphill += r[k] * step_k;
                speed += step_k * step_k;
              }
            const bool slowing = momentum_age > momentum_build_up && speed < previous_speed;
            previous_speed     = speed;
            momentum_age       = (uphill > 0 || slowing) ? 1 : momentum_age + 1;
            const double theta = (momentum_age - 1.) / (momentum_age + 2.);
            for (unsigned int k = 0; k < x.size(); ++k)
              x[k] = std::min(step_point[k] + theta * (step_point[k] - previous_step_point[k]),
                              bound[k]);
            previous_step_point = step_point;
          }
        else
          x = step_point;

        problem.evaluate(x, r);
        const IterationRecord rec =
          measure(first_iteration + n, problem.state(), &previous_pressure);
        observe(rec, problem.state());
        result.iterations = n;

        double measure_of_rule = rec.max_change;
        if (settings.stopping_rule == "global change")
          measure_of_rule = rec.sum_change;
        else if (settings.stopping_rule == "global norm change")
          measure_of_rule = std::abs(rec.pressure_norm - previous.pressure_norm);
        result.last_change = measure_of_rule;

        if (!std::isfinite(rec.max_change) || !std::isfinite(rec.pressure_norm))
          {
            result.diverged    = true;
            result.stop_reason = "diverged: the pressure is not a finite number";
            return result;
          }
        if (n == 1)
          first_change = rec.max_change;
        else if (first_change > 0 &&
                 rec.max_change > settings.divergence_factor * first_change)
          {
            result.diverged    = true;
            result.stop_reason = "diverged: the pressure change grew beyond the "
                                 "divergence factor times its first value";
            return result;
          }
        // Too large a step need not blow up: the projection can trap the
        // iterate in a cycle (p = 0 <-> p large) whose change never falls.
        // A converging iteration falls below its first change at once.
        unchanged_or_growing = (n > 1 && rec.max_change >= first_change && first_change > 0) ?
                                 unchanged_or_growing + 1 : 0;
        if (unchanged_or_growing >= oscillation_window)
          {
            result.diverged    = true;
            result.stop_reason = "diverged: the pressure change stayed at or above "
                                 "its first value for " +
                                 std::to_string(oscillation_window) + " iterations";
            return result;
          }
        const double scale_of_rule =
          !settings.relative_tolerance     ? 1. :
          settings.stopping_rule == "local" ? problem.state().pressure.linfty_norm() :
                                              rec.pressure_norm;
        // A change of exactly zero is a fixed point, also when the relative
        // threshold is zero (no contact, p = 0).
        if (measure_of_rule < settings.tolerance * scale_of_rule || measure_of_rule == 0)
          {
            result.converged   = true;
            result.stop_reason = settings.stopping_rule;
            return result;
          }
        previous_pressure = problem.state().pressure;
        previous          = rec;
      }
    result.stop_reason = "iteration cap";
    return result;
  }

  double stable_step_limit(ContactProblem &problem, const unsigned int n_steps)
  {
    const unsigned int n = problem.bound().size();
    Vector<double>     v(n), w(n);
    // A start vector with components along every eigenvector of a
    // grid-symmetric operator: not symmetric itself.
    for (unsigned int k = 0; k < n; ++k)
      v[k] = 1. + 0.37 * std::sin(1. + 7.3 * k);
    v /= v.l2_norm();
    double lambda = 0;
    for (unsigned int s = 0; s < n_steps; ++s)
      {
        problem.apply_linear(v, w);
        lambda = v * w;
        const double norm = w.l2_norm();
        if (!(norm > 0))
          break;
        v = w;
        v /= norm;
      }
    return 2. / (1.02 * lambda);
  }
} // namespace dualcontact
