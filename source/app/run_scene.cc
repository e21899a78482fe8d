#include <dualcontact/app/progress.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/engine/engine.h>
#include <dualcontact/iteration/driver.h>
#include <dualcontact/iteration/spectrum.h>
#include <dualcontact/loading/force_control.h>
#include <dualcontact/output/history.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  std::string output_directory(const CommandLine &cl, const SceneParameters &scene)
  {
    if (!cl.output_directory.empty())
      return cl.output_directory;
    if (!scene.output.directory.empty())
      return scene.output.directory;
    return "output/" + std::filesystem::path(cl.scene_file).stem().string();
  }

  namespace
  {
    /** The output directory is checked on one rank; every rank learns the verdict. */
    std::string prepare_directory(const CommandLine &cl, const SceneParameters &scene,
                                  const EntryLocator &locate, MPI_Comm comm, const bool root)
    {
      const std::string dir = output_directory(cl, scene);
      std::string       problem;
      if (root)
        try
          {
            const std::string origin = !cl.output_directory.empty() ? "--output" :
                                       !scene.output.directory.empty() ?
                                         locate("Output/Directory") + ": entry 'Output/Directory'" :
                                         cl.scene_file;
            prepare_output_directory(dir, origin);
          }
        catch (const InputError &e)
          {
            problem = e.what();
          }
      problem = dealii::Utilities::MPI::broadcast(comm, problem);
      if (!problem.empty())
        throw InputError(problem);
      return dir;
    }

    /** The contact solve of one scene: the form, the scheme, the loop, the load path. */
    class ContactSolve
    {
    public:
      ContactSolve(const SceneParameters &scene, ContactEngine &engine, const std::string &dir,
                   const bool root, std::ostream &screen)
        : scene(scene)
        , engine(engine)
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

      /** Solve, catching a failed linear solve into the outcome. */
      void run(dealii::TimerOutput &timer)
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
            }
          catch (const LinearSolverFailure &e)
            {
              outcome.failure            = e.what();
              outcome.result.converged   = false;
              outcome.result.stop_reason = std::string("linear solver failed: ") + e.what();
            }
        }
        outcome.iterations            = next_iteration > 0 ? next_iteration - 1 : 0;
        outcome.contact_solve_seconds = section_seconds(timer, "contact solve");
      }

      /** The final state; zeros if a solve failed before the first one existed. */
      SurfaceState final_state() const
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
        return state;
      }

      RunOutcome               outcome;
      const ContactConstraint &final_constraint() const { return constraint; }

    private:
      const SceneParameters           &scene;
      ContactEngine                   &engine;
      const std::string                directory;
      const bool                       root;
      ContactConstraint                constraint;
      std::unique_ptr<Formulation>     form;
      std::unique_ptr<Scheme>          scheme;
      std::unique_ptr<HistoryWriter>   history;
      ProgressReport                   progress;
      SurfaceField                     x;
      unsigned int                     next_iteration = 0;

      DepthSolve solve_at_depth(const double depth, const unsigned int step)
      {
        outcome.depth      = depth;
        outcome.load_steps = step;
        constraint         = engine.constraint_at(depth);
        form->set_gap(constraint.gap);
        form->project(x); // the dual iterate must stay admissible when the stamp moves
        ConvergenceMonitor monitor(scene.solver.monitor, scheme->monotone());
        const IterationResult r =
          run_iteration(*form, *scheme, monitor, outcome.step, x,
                        [this](const IterationRecord &rec, const SurfaceState &state) {
                          observe(rec, state);
                        },
                        next_iteration);
        next_iteration += r.iterations + 1;
        return DepthSolve{total_normal_force(form->state().traction, constraint,
                                             engine.body().point_areas(), engine.symmetry_factor()),
                          r};
      }

      void solve_for_force()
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

      /**
       * The static tangential problem: the stamp moves rigidly by the shift
       * in equal steps at the depth reached; within a step a sticking point
       * moves with it. The gap is not moved with the stamp (a small shift,
       * as in Cattaneo-Mindlin).
       */
      void shift_tangentially()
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

      /** history.csv and the profiles of Output/Profile iterations, as the run goes. */
      void observe(const IterationRecord &rec, const SurfaceState &state)
      {
        const auto &wanted = scene.output.profile_iterations;
        const bool profile = std::find(wanted.begin(), wanted.end(), rec.iteration) != wanted.end();
        // Profiles may need an operator application: every rank takes part.
        Columns columns;
        if (profile)
          columns = engine.profile(state, constraint);
        if (!root)
          return;
        progress.update(rec);
        history->write(rec, outcome.load_steps, outcome.depth, 0. - engine.at_centre(state.pressure()));
        if (profile)
          {
            std::ostringstream name;
            name << directory << "/profile_iteration_" << std::setw(4) << std::setfill('0')
                 << rec.iteration << ".csv";
            write_csv(name.str(), columns);
          }
      }
    };

    /** The exit status, with its message on the error stream (rank 0). */
    int exit_status(const RunOutcome &outcome, const std::string &dir, const bool root)
    {
      dealii::ConditionalOStream out(std::cerr, root);
      const IterationResult &result = outcome.result;
      if (!outcome.failure.empty())
        {
          out << "dualcontact: error: " << result.stop_reason << "\n";
          return ExitCode::linear_solver_failed;
        }
      if (result.diverged)
        {
          out << "dualcontact: error: the iteration " << result.stop_reason
              << " (try a smaller Solver/Step size); the history so far is in " << dir
              << "/history.csv\n";
          return ExitCode::diverged;
        }
      if (!result.converged)
        {
          out << "dualcontact: error: not converged (" << result.stop_reason
              << "); the history is in " << dir << "/history.csv\n";
          return ExitCode::not_converged;
        }
      return ExitCode::converged;
    }
  } // namespace

  int run_scene(const CommandLine &cl, const SceneParameters &scene, const ParameterHandler &prm,
                const EntryLocator &locate, MPI_Comm comm)
  {
    const auto started = std::chrono::steady_clock::now();
    const bool root    = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    dealii::ConditionalOStream out(std::cout, root);
    const std::string          dir = prepare_directory(cl, scene, locate, comm, root);
    if (root)
      write_file_atomically(dir + "/parameters.prm", [&](std::ostream &o) {
        prm.print_parameters(o, ParameterHandler::ShortPRM);
      });

    // Timings of every part; local to this rank, so no part's timer is collective.
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    const auto          stamp  = make_stamp(scene.stamp);
    const auto          engine = make_engine({scene, cl.scene_file, *stamp, comm, locate, timer});
    out << "dualcontact: " << cl.scene_file << " -> " << dir << "/\n"
        << "  " << engine->describe() << ", " << algorithm_choices.name(scene.contact.algorithm)
        << " iteration, " << condition_choices.name(scene.contact.condition)
        << " condition, stamp " << scene.stamp.shape << ", depth "
        << format_number(scene.loading.depth) << std::endl;
    ContactSolve solve(scene, *engine, dir, root, std::cout);
    solve.run(timer);
    solve.outcome.started = started;

    const SurfaceState state = solve.final_state();
    const RunContext   context{scene,           *engine, *stamp, state, solve.final_constraint(),
                               solve.outcome,   dir,     root,   comm};
    Summary                  summary;
    std::vector<std::string> lines;
    for (const auto &postprocessor : make_postprocessors())
      for (const auto &line : postprocessor->execute(context, summary))
        lines.push_back(line);
    if (root)
      write_file_atomically(dir + "/summary.json", [&](std::ostream &o) { summary.write_json(o); });

    const IterationResult &result = solve.outcome.result;
    if (scene.loading.mode == LoadingMode::force)
      out << "  depth found " << format_number(solve.outcome.depth) << " after "
          << solve.outcome.load_steps << " load steps\n";
    out << "  " << (result.converged ? "converged" : "NOT converged") << " after "
        << solve.outcome.iterations << " iterations (" << result.stop_reason << "), step rho = "
        << format_number(solve.outcome.step, 4) << "\n";
    for (const auto &line : lines)
      out << "  " << line << "\n";
    std::cout.flush();
    return exit_status(solve.outcome, dir, root);
  }
} // namespace dualcontact
