#include <dualcontact/app/contact_solve.h>
#include <dualcontact/iteration/driver.h>
#include <dualcontact/iteration/spectrum.h>
#include <dualcontact/loading/free_rolling.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  ContactSolve::ContactSolve(const SceneParameters &scene, ContactEngine &engine,
                             const Stamp &stamp, const std::string &dir, const bool root,
                             std::ostream &screen)
    : scene(scene)
    , engine(engine)
    , stamp(stamp)
    , directory(dir)
    , root(root)
    , constraint(engine.constraint_at(scene.loading.depth))
    , form(make_formulation(scene.contact.algorithm, engine.body(), *scene.contact.law,
                            constraint.gap))
    , scheme(scheme_registry().create(scene.solver.scheme))
    , progress(screen, scene.output.progress_interval)
  {
    outcome.depth = scene.loading.depth;
    if (root)
      history = std::make_unique<HistoryWriter>(dir + "/history.csv");
    form->initial_iterate(scene.solver.initial_pressure, x);
  }

  void ContactSolve::run(dealii::TimerOutput &timer)
  {
    {
      dealii::TimerOutput::Scope scope(timer, "contact solve");
      try
        {
          outcome.step = scheme->uses_step() ? scene.solver.step_size : 0.;
          // The step-size estimate solves too: inside, so a failed solve is reported.
          if (scheme->uses_step() &&
              scene.solver.step_meaning == StepMeaning::fraction_of_stable_limit)
            outcome.step *= stable_step_limit(*form) * scheme->stable_step_factor();
          if (scene.loading.mode == LoadingMode::force)
            solve_for_force();
          else
            outcome.result = solve_at_depth(outcome.depth, 1).iteration;
          if (scene.loading.has_tangential_shift() && outcome.result.converged)
            shift_tangentially();
          if (scene.loading.rolling.rolls() && outcome.result.converged)
            roll();
        }
      catch (const LinearSolverFailure &e)
        {
          outcome.failure            = e.what();
          outcome.result.converged   = false;
          outcome.result.stop_reason = std::string("linear solver failed: ") + e.what();
        }
    }
    if (history && history->failed())
      {
        outcome.files_complete = false;
        outcome.warnings.push_back({"output_incomplete", "history.csv could not be written whole (disk full?): "
                                                         "it ends early, the run went on"});
      }
    outcome.iterations            = next_iteration > 0 ? next_iteration - 1 : 0;
    outcome.contact_solve_seconds = section_seconds(timer, "contact solve");
  }

  SurfaceState ContactSolve::final_state() const
  {
    SurfaceState state = form->state();
    const auto   n     = engine.body().n_points();
    if (state.traction.n_points() != n)
      {
        state.traction.reinit(n, form->n_components());
        state.displacement.reinit(n, form->n_components());
        state.sets = ContactSets(n);
        state.sets.separated.add_range(0, n);
      }
    else if (rolling)
      state.rolling_slip = rolling->slip(state, constraint);
    return state;
  }

  DepthSolve ContactSolve::solve_at_depth(const double depth, const unsigned int step)
  {
    outcome.depth      = depth;
    outcome.load_steps = step;
    constraint         = engine.constraint_at(depth);
    form->set_gap(constraint.gap);
    form->project(x); // the dual iterate must stay admissible when the stamp moves
    // An unsymmetric operator takes the first-order change off its monotone course.
    ConvergenceMonitor    monitor(scene.solver.monitor, scheme->monotone() && form->symmetric());
    const IterationResult r = run_iteration(
      *form, *scheme, monitor, outcome.step, x,
      [this](const IterationRecord &rec, const SurfaceState &state) { observe(rec, state); },
      next_iteration);
    next_iteration += r.iterations + 1;
    return DepthSolve{total_normal_force(form->state().traction, constraint,
                                         engine.body().point_areas(), engine.symmetry_factor()),
                      r};
  }

  void ContactSolve::solve_for_force()
  {
    const auto &loading = scene.loading;
    const auto  control = find_depth_for_force(
      loading.force, loading.force_tolerance, loading.max_load_steps, loading.depth,
      [this](const double d, const unsigned int step) { return solve_at_depth(d, step); });
    outcome.result = control.last;
    if (outcome.result.converged && !control.converged)
      {
        outcome.result.converged   = false;
        outcome.result.stop_reason = "load step cap: the force did not reach its target";
      }
  }

  // The gap is not moved with the stamp (a small shift, as in Cattaneo-Mindlin).
  void ContactSolve::shift_tangentially()
  {
    const auto        &loading = scene.loading;
    const unsigned int steps   = loading.tangential_steps;
    Tensor<1, 3>       increment;
    increment[0] = loading.tangential_shift[0] / steps;
    increment[1] = loading.tangential_shift[1] / steps;
    for (unsigned int s = 1; s <= steps && outcome.result.converged; ++s)
      {
        SurfaceField target = form->state().displacement;
        for (unsigned int k = 0; k < target.n_points(); ++k)
          {
            const auto frame = contact_frame(constraint.direction[k]);
            for (unsigned int j = 1; j < target.n_components(); ++j)
              target(k, j) += increment * frame[j];
          }
        form->set_tangential_target(target);
        outcome.result = solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
      }
  }

  double ContactSolve::longitudinal_force() const
  {
    return tangential_force(form->state().traction, constraint, engine.body().point_areas(),
                            engine.symmetry_factor())[0];
  }

  void ContactSolve::roll()
  {
    const RollingParameters &parameters = scene.loading.rolling;
    rolling.emplace(parameters, engine.rolling_path(), stamp, scene.stamp.radius, outcome.depth);
    if (parameters.mode != RollingMode::free)
      {
        march_to_steady_state();
        outcome.longitudinal_creepage = rolling->longitudinal_creepage();
        return;
      }
    // The first secant step from Kalker's linear slope, dF_x/dxi = -G_c c^2 C11
    // with G_c = 2 G and C11 ~ 4 (c^2 the contact area over pi).
    double area = 0;
    for (unsigned int k = 0; k < form->n_points(); ++k)
      area += form->state().sets.in_contact(k) ? engine.body().point_areas()[k] : 0.;
    const double slope = -2 * scene.material.shear_modulus * (area / M_PI) * 4.;
    const double f_P   = scene.contact.law->friction_coefficient() *
                       total_normal_force(form->state().traction, constraint,
                                          engine.body().point_areas(), engine.symmetry_factor());
    const auto found = find_free_rolling_creepage(
      parameters.longitudinal_creepage, slope, parameters.free_force_tolerance * f_P,
      parameters.max_creepage_updates, [this](const double xi) -> std::optional<double> {
        rolling->set_longitudinal_creepage(xi);
        if (!march_to_steady_state())
          return {};
        if (root)
          std::cout << "  free rolling: creepage " << std::setprecision(6) << xi << ", F_x "
                    << longitudinal_force() << std::endl;
        return longitudinal_force();
      });
    outcome.creepage_updates      = found.updates;
    outcome.longitudinal_creepage = found.creepage;
    if (outcome.result.converged && !found.converged)
      {
        outcome.result.converged   = false;
        outcome.result.stop_reason = "free rolling: F_x did not vanish within the creepage updates";
      }
  }

  bool ContactSolve::march_to_steady_state()
  {
    const RollingParameters &parameters = scene.loading.rolling;
    if (parameters.method == RollingMethod::direct)
      {
        form->set_target_rule(
          [this](const SurfaceState &state) { return rolling->target(state, constraint); });
        outcome.result = solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
        return outcome.result.converged;
      }
    for (unsigned int step = 1; step <= parameters.max_steps; ++step)
      {
        const SurfaceField before = form->state().traction;
        form->set_tangential_target(rolling->target(form->state(), constraint));
        outcome.result = solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
        ++outcome.rolling_steps;
        if (!outcome.result.converged)
          return false;
        const SurfaceField &after = form->state().traction;
        double              change = 0, peak = 0;
        for (unsigned int i = 0; i < after.values().size(); ++i)
          change = std::max(change, std::abs(after.values()[i] - before.values()[i]));
        for (unsigned int k = 0; k < after.n_points(); ++k)
          peak = std::max(peak, -after(k, 0));
        const double relative = peak > 0 ? change / peak : 0.;
        if (root)
          {
            std::ostringstream line;
            line << std::setprecision(3) << "rolling step " << step << ": traction change "
                 << relative << " of the peak pressure (steady below "
                 << parameters.steady_tolerance << ")";
            progress.note(line.str());
          }
        if (relative < parameters.steady_tolerance)
          return true;
      }
    outcome.result.converged   = false;
    outcome.result.stop_reason = "rolling step cap: no steady state reached";
    return false;
  }

  void ContactSolve::observe(const IterationRecord &rec, const SurfaceState &state)
  {
    const auto &wanted  = scene.output.profile_iterations;
    const bool  profile = std::find(wanted.begin(), wanted.end(), rec.iteration) != wanted.end();
    // Profiles may need an operator application: every rank takes part.
    Columns columns;
    if (profile)
      columns = engine.profile(state, constraint);
    write_iteration_fields(rec.iteration, state);
    if (!root)
      return;
    progress.update(rec);
    // The centre pressure as summary.json reports it: the pressure field's value.
    const double centre = engine.at_centre(engine.body().pointwise_pressure(state.pressure()));
    history->write(rec, outcome.load_steps, outcome.depth, 0. - centre);
    if (profile)
      {
        try
          {
            write_csv(directory + "/" + iteration_stem("profile", rec.iteration) + ".csv", columns);
          }
        catch (const OutputError &e)
          {
            outcome.files_complete = false;
            outcome.warnings.push_back({"output_incomplete", e.what()});
          }
      }
  }

  void ContactSolve::write_iteration_fields(const unsigned int iteration, const SurfaceState &state)
  {
    const auto &wanted = scene.output.field_iterations;
    if (!scene.output.write_vtu || std::find(wanted.begin(), wanted.end(), iteration) == wanted.end() ||
        !(root || engine.fields_on_every_rank()))
      return;
    try
      {
        const std::string file = engine.write_fields(directory, state, constraint, iteration);
        outcome.field_files.emplace_back(iteration, file);
      }
    catch (const OutputError &e)
      {
        outcome.files_complete = false;
        outcome.warnings.push_back({"output_incomplete", e.what()});
      }
  }
} // namespace dualcontact
