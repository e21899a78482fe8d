#include <dualcontact/app/contact_solve.h>
#include <dualcontact/iteration/driver.h>
#include <dualcontact/iteration/spectrum.h>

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
      const bool                 warm = solved_before;
      solved_before                   = true;
      try
        {
          if (warm)
            solve_from_last_answer();
          else
            solve_first();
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
    if (history && history->failed() && outcome.files_complete)
      {
        outcome.files_complete = false;
        outcome.warnings.push_back({"output_incomplete", "history.csv could not be written whole (disk full?): "
                                                         "it ends early, the run went on"});
      }
    outcome.iterations            = next_iteration > 0 ? next_iteration - 1 : 0;
    outcome.contact_solve_seconds = section_seconds(timer, "contact solve");
  }

  void ContactSolve::solve_first()
  {
    if (first_contact && !resumed)
      if (auto guess = first_contact(constraint.gap, engine.body().point_areas(), outcome))
        form->expect_contact(std::move(*guess));
    // The step-size estimate solves too: inside, so a failed solve is reported.
    outcome.step = first_step();
    if (!resumed || resumed->stage == SolveStage::normal)
      {
        if (scene.loading.mode != LoadingMode::depth)
          outcome.result = hold_load(resumed ? resumed->depth : scene.loading.depth,
                                     resumed ? resumed->load_steps : 1, false);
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
  }

  // The scene's load has moved (a sweep's next point): from the last answer,
  // with its step rho. A rolling scene goes straight to its steady state,
  // which holds the depth or force itself; the normal stage would solve the
  // last point's rolling problem once more.
  void ContactSolve::solve_from_last_answer()
  {
    const auto &loading = scene.loading;
    if (loading.rolling.rolls())
      {
        if (loading.mode == LoadingMode::depth)
          outcome.depth = loading.depth;
        outcome.result.converged = true;
        return;
      }
    if (loading.mode != LoadingMode::depth)
      outcome.result = hold_load(outcome.depth, outcome.load_steps + 1, false);
    else
      outcome.result = solve_at_depth(loading.depth, outcome.load_steps + 1).iteration;
  }

  double ContactSolve::first_step()
  {
    if (resumed)
      return resumed->step_size;
    if (!scheme->traits.uses_step || scene.solver.step_meaning != StepMeaning::fraction_of_stable_limit)
      return scheme->traits.uses_step ? scene.solver.step_size : 0.;
    // On a large finite body each power-iteration step is an elastic solve: say so.
    const auto talk = [&](const unsigned int s) {
      if (root)
        progress.note("estimating the stable step: power iteration " + std::to_string(s) + " of 30");
    };
    return scene.solver.step_size * stable_step_limit(*form, 30, talk) * scheme->traits.stable_step_factor;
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
    const bool         monotone = scheme->traits.monotone && form->symmetric() && form->n_components() == 1;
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

  double ContactSolve::mean_gap() const
  {
    const Vector<double> &areas = engine.body().point_areas();
    const SurfaceState   &state = form->state();
    double                integral = 0, surface = 0;
    for (unsigned int k = 0; k < areas.size(); ++k)
      {
        const double u = state.displacement.n_points() == areas.size() ? state.displacement(k, 0) : 0.;
        integral += areas[k] * (constraint.gap[k] - u);
        surface += areas[k];
      }
    return integral / surface;
  }

  IterationResult ContactSolve::hold_load(const double initial_depth, const unsigned int first_load_step,
                                          const bool near_target)
  {
    const auto &loading  = scene.loading;
    const auto  finished = [](const ForceControlResult &control, const std::string &quantity) {
      IterationResult result = control.last;
      if (result.converged && !control.converged)
        {
          result.converged   = false;
          result.stop_reason = "load step cap: the " + quantity + " did not reach its target";
        }
      return result;
    };
    const unsigned int last_step = first_load_step - 1 + loading.max_load_steps;
    if (loading.mode == LoadingMode::force)
      return finished(find_depth_for_force(
                        loading.force, loading.force_tolerance, last_step, initial_depth,
                        [this](const double d, const unsigned int step) { return solve_at_depth(d, step); },
                        first_load_step, near_target),
                      "force");
    // Mean-gap control. The normal gap is the stamp's height less the depth,
    // so the mean gap before contact is the current gap's mean plus the
    // depth. The closure, that less the mean gap, grows from zero with the
    // depth as the force does, and never faster than the depth: the same
    // outer search finds it, from the closure itself as the depth. A mean
    // gap beyond the one before contact is the stamp held clear of the surface.
    double before = 0, surface = 0;
    for (unsigned int k = 0; k < constraint.gap.size(); ++k)
      before += engine.body().point_areas()[k] * constraint.gap[k], surface += engine.body().point_areas()[k];
    before = before / surface + constraint_depth;
    const double closure = before - loading.mean_gap;
    if (closure <= 0)
      return solve_at_depth(closure, first_load_step).iteration;
    return finished(find_depth_for_force(
                      closure, loading.force_tolerance, last_step, near_target ? initial_depth : closure,
                      [this, before](const double d, const unsigned int step) {
                        DepthSolve s = solve_at_depth(d, step);
                        s.force      = before - mean_gap();
                        return s;
                      },
                      first_load_step, near_target),
                    "mean gap");
  }

  // Under force control the depth follows every tangential and rolling step:
  // unless nu = 0.5 the tangential traction moves the normal force.
  IterationResult ContactSolve::solve_stage_step()
  {
    if (scene.loading.mode != LoadingMode::depth)
      return hold_load(outcome.depth, outcome.load_steps + 1, true);
    return solve_at_depth(outcome.depth, outcome.load_steps + 1).iteration;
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
            outcome.result = solve_stage_step();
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
        outcome.result = solve_stage_step();
      }
  }

  void ContactSolve::observe(const IterationRecord &rec, const SurfaceState &state)
  {
    const auto &wanted  = scene.output.profile_iterations;
    const bool  profile = std::find(wanted.begin(), wanted.end(), rec.iteration) != wanted.end();
    // Profiles may need an operator application: every rank takes part.
    Columns columns;
    if (profile)
      columns = engine.output().profile(state, constraint);
    write_iteration_fields(rec.iteration, state);
    write_checkpoint_if_due(rec.iteration, false);
    if (!root)
      return;
    progress.update(rec);
    // The centre pressure as summary.json reports it: the pressure field's value.
    // (A normal component alone is the traction's values: not copied out.)
    const double centre = engine.output().at_centre(engine.body().pressure_field(
      state.traction.n_components() == 1 ? state.traction.values() : state.normal_traction()));
    if (history)
      history->write(rec, outcome.load_steps, outcome.depth, centre);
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
    if (!fields_wanted(iteration) || !(root || engine.output().fields_on_every_rank()))
      return;
    try
      {
        const std::string file =
          engine.output().write_fields(directory, state, constraint, field_label_of_iteration(iteration));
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
