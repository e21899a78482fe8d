#include <dualcontact/app/contact_solve.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/engine/engine.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <filesystem>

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
    ContactSolve solve(scene, *engine, *stamp, dir, root, std::cout);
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
