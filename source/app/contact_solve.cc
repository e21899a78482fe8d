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
                             std::ostream &screen, const std::optional<Checkpoint> &resume)
    : scene(scene)
    , engine(engine)
    , stamp(stamp)
    , directory(dir)
    , root(root)
    , constraint(engine.constraint_at(scene.loading.depth))
    , constraint_depth(scene.loading.depth)
    , form(make_formulation(scene.contact.algorithm, engine.body(), *scene.contact.law,
                            constraint.gap))
    , scheme(scheme_registry().create(scene.solver.scheme))
    , progress(screen, scene.output.progress_interval)
  {
    outcome.depth = scene.loading.depth;
    if (root && !dir.empty())
      history = std::make_unique<HistoryWriter>(dir + "/history.csv", resume ? resume->iteration : 0);
    form->initial_iterate(scene.solver.initial_pressure, x);
    if (resume)
      resume_from(*resume);
  }

  void ContactSolve::resume_from(const Checkpoint &c)
  {
    if (c.iterate.n_points() != x.n_points() || c.iterate.n_components() != x.n_components())
      throw InputError("checkpoint.txt holds " + std::to_string(c.iterate.n_points()) + " points x " +
                       std::to_string(c.iterate.n_components()) + " components, but this scene has " +
                       std::to_string(x.n_points()) + " x " + std::to_string(x.n_components()) +
                       ": it was written for another mesh or contact law");
    resumed        = c;
    x              = c.iterate;
    next_iteration = c.iteration;
    outcome.depth  = c.depth;
  }

  void ContactSolve::run(dealii::TimerOutput &timer)
  {
    {
      dealii::TimerOutput::Scope scope(timer, "contact solve");
      try
        {
          if (first_contact && !resumed)
            if (auto guess = first_contact(constraint.gap, engine.body().point_areas(), outcome))
              form->expect_contact(std::move(*guess));
          // The step-size estimate solves too: inside, so a failed solve is reported.
          outcome.step = first_step();
          if (!resumed || resumed->stage == SolveStage::normal)
            {
              if (scene.loading.mode == LoadingMode::force)
                solve_for_force();
              else
                outcome.result = solve_at_depth(outcome.depth, resumed ? resumed->load_steps : 1).iteration;
            }
          else
            {
              // Resumed past the normal stage: it converged before the
              // checkpoint. The step in progress then is done again, and
              // counts once: the count before it.
              outcome.load_steps       = resumed->load_steps - 1;
              outcome.result.converged = true;
            }
          if (scene.loading.has_tangential_shift() && outcome.result.converged)
            shift_tangentially(resumed && resumed->stage == SolveStage::tangential ? resumed->stage_step : 1);
          if (scene.loading.rolling.rolls() && outcome.result.converged)
            roll();
          // Stopped by the iteration cap: a checkpoint of the last iterate, to go on from.
          if (!outcome.result.converged && !outcome.result.diverged)
            write_checkpoint_if_due(next_iteration > 0 ? next_iteration - 1 : 0, true);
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

  double ContactSolve::first_step()
  {
    if (resumed)
      return resumed->step_size;
    if (!scheme->uses_step() || scene.solver.step_meaning != StepMeaning::fraction_of_stable_limit)
      return scheme->uses_step() ? scene.solver.step_size : 0.;
    // On a large finite body each power-iteration step is an elastic solve: say so.
    const auto talk = [&](const unsigned int s) {
      if (root)
        progress.note("estimating the stable step: power iteration " + std::to_string(s) + " of 30");
    };
    return scene.solver.step_size * stable_step_limit(*form, 30, talk) * scheme->stable_step_factor();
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
    // The constraint depends on the depth alone: rebuilt when the stamp
    // moves (force control), not at every tangential or rolling step.
    if (depth != constraint_depth)
      {
        constraint       = engine.constraint_at(depth);
        constraint_depth = depth;
        form->set_gap(constraint.gap);
      }
    form->project(x); // the dual iterate must stay admissible when the stamp moves
    // An unsymmetric operator takes the first-order change off its monotone
    // course, and so does Coulomb's law: its disc's radius f |p| moves with
    // the pressure, so the step is no projection onto one convex set (with
    // nu = 0.3 and f = 100 the change jumped 30-fold once and then fell).
    const bool         monotone = scheme->monotone() && form->symmetric() && form->n_components() == 1;
    ConvergenceMonitor monitor(scene.solver.monitor, monotone);
    const IterationResult r = run_iteration(
      *form, *scheme, monitor, outcome.step, x,
      [this](const IterationRecord &rec, const SurfaceState &state) { observe(rec, state); },
      next_iteration, [this](const unsigned int N) { return fields_wanted(N); });
    next_iteration += r.iterations + 1;
    return DepthSolve{total_normal_force(form->state().traction, constraint,
                                         engine.body().point_areas(), engine.symmetry_factor()),
                      r};
  }

  void ContactSolve::solve_for_force()
  {
    const auto &loading = scene.loading;
    const auto  control = find_depth_for_force(
      loading.force, loading.force_tolerance, loading.max_load_steps,
      resumed ? resumed->depth : loading.depth,
      [this](const double d, const unsigned int step) { return solve_at_depth(d, step); },
      resumed ? resumed->load_steps : 1);
    outcome.result = control.last;
    if (outcome.result.converged && !control.converged)
      {
        outcome.result.converged   = false;
        outcome.result.stop_reason = "load step cap: the force did not reach its target";
      }
  }

  // The gap is not moved with the stamp (a small shift, as in Cattaneo-Mindlin).
  void ContactSolve::shift_tangentially(const unsigned int first_step)
  {
    const auto        &loading = scene.loading;
    const unsigned int steps   = loading.tangential_steps;
    Tensor<1, 3>       increment;
    increment[0] = loading.tangential_shift[0] / steps;
    increment[1] = loading.tangential_shift[1] / steps;
    stage        = SolveStage::tangential;
    for (unsigned int s = first_step; s <= steps && outcome.result.converged; ++s)
      {
        stage_step = s;
        progress.set_outer_step("tangential step", s, steps);
        if (auto stored = resumed_target(SolveStage::tangential, s))
          {
            form->set_tangential_target(*stored);
            outcome.result = solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
            continue;
          }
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
    stage = SolveStage::rolling;
    const bool resuming = resumed && resumed->stage == SolveStage::rolling;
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
      resuming ? resumed->creepage : parameters.longitudinal_creepage, slope, parameters.free_force_tolerance * f_P,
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
    // Resumed within a march: from its step, with its target (once; free
    // rolling's later creepages march from step 1).
    unsigned int                first = 1;
    std::optional<SurfaceField> stored;
    if (resumed && resumed->stage == SolveStage::rolling && resumed->stage_step > 0)
      {
        first                = resumed->stage_step;
        stored               = resumed_target(SolveStage::rolling, first);
        resumed->stage_step  = 0;
      }
    for (unsigned int step = first; step <= parameters.max_steps; ++step)
      {
        stage_step                         = step;
        const bool         from_checkpoint = step == first && stored;
        const SurfaceField before          = form->state().traction;
        form->set_tangential_target(from_checkpoint ? *stored : rolling->target(form->state(), constraint));
        outcome.result = solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
        ++outcome.rolling_steps;
        if (!outcome.result.converged)
          return false;
        if (from_checkpoint) // the step before the checkpoint is not known: no steadiness test
          continue;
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
    write_checkpoint_if_due(rec.iteration, false);
    if (!root)
      return;
    progress.update(rec);
    // The centre pressure as summary.json reports it: the pressure field's value.
    const double centre = engine.at_centre(engine.body().pointwise_pressure(state.pressure()));
    if (history)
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

  bool ContactSolve::fields_wanted(const unsigned int iteration) const
  {
    const auto &wanted = scene.output.field_iterations;
    return scene.output.write_vtu && std::find(wanted.begin(), wanted.end(), iteration) != wanted.end();
  }

  void ContactSolve::write_iteration_fields(const unsigned int iteration, const SurfaceState &state)
  {
    if (!fields_wanted(iteration) || !(root || engine.fields_on_every_rank()))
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

  std::optional<SurfaceField> ContactSolve::resumed_target(const SolveStage at, const unsigned int step)
  {
    if (!resumed || resumed->stage != at || resumed->stage_step != step || !resumed->tangential_target)
      return {};
    std::optional<SurfaceField> target = resumed->tangential_target;
    resumed->tangential_target.reset(); // once: later steps make their own
    return target;
  }

  void ContactSolve::write_checkpoint_if_due(const unsigned int iteration, const bool now)
  {
    const double interval = scene.output.checkpoint_interval;
    const auto   clock    = std::chrono::steady_clock::now();
    if (!root || interval < 0 ||
        (!now && std::chrono::duration<double>(clock - last_checkpoint).count() < interval))
      return;
    last_checkpoint = clock;
    Checkpoint c;
    c.stage      = stage;
    c.stage_step = stage == SolveStage::normal ? 0 : stage_step;
    c.iteration  = iteration;
    c.load_steps = outcome.load_steps;
    c.depth      = outcome.depth;
    c.step_size  = outcome.step;
    c.creepage   = rolling ? rolling->longitudinal_creepage() : 0.;
    c.iterate    = x;
    if (stage != SolveStage::normal && form->fixed_tangential_target().n_points() > 0)
      c.tangential_target = form->fixed_tangential_target();
    try
      {
        write_checkpoint(directory + "/" + checkpoint_file_name(), c);
      }
    catch (const OutputError &e)
      {
        if (outcome.files_complete) // one warning, not one per iteration
          outcome.warnings.push_back({"output_incomplete", e.what()});
        outcome.files_complete = false;
      }
  }
} // namespace dualcontact
