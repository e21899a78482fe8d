#include <dualcontact/app/checkpoint.h>
#include <dualcontact/app/contact_solve.h>
#include <dualcontact/app/failure_record.h>
#include <dualcontact/app/nested_start.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/app/screen_log.h>
#include <dualcontact/app/sweep.h>
#include <dualcontact/base/version.h>
#include <dualcontact/engine/engine.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

namespace dualcontact
{
  std::string output_directory(const CommandLine &cl, const std::string &scene_directory)
  {
    if (!cl.output_directory.empty())
      return cl.output_directory;
    if (!scene_directory.empty())
      return scene_directory;
    return "output/" + std::filesystem::path(cl.scene_file).stem().string();
  }

  namespace
  {
    /** The output directory is checked on one rank; every rank learns the verdict. */
    std::string prepare_directory(const CommandLine &cl, const SceneParameters &scene,
                                  const EntryLocator &locate, MPI_Comm comm, const bool root)
    {
      const std::string dir = output_directory(cl, scene.output.directory);
      std::string       problem;
      if (root)
        try
          {
            const std::string origin = !cl.output_directory.empty() ? "--output" :
                                       !scene.output.directory.empty() ?
                                         locate("Output/Directory") + ": entry 'Output/Directory'" :
                                         cl.scene_file;
            prepare_output_directory(dir, origin);
            lock_output_directory(dir);
            // A resumed run goes on with the files it wrote.
            const bool fresh = cl.resume_directory.empty();
            if (const unsigned n = fresh ? remove_earlier_results(dir) : 0)
              std::cout << "dualcontact: removed " << n << " result file(s) of an earlier run from "
                        << dir << "/" << std::endl;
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

    /**
     * The parameters as printed, with a relative mesh file made absolute:
     * it was relative to the scene's folder, and parameters.prm lives in the
     * output directory, so that it reruns as it stands.
     */
    std::string with_absolute_paths(const std::string &printed, const std::string &scene_file)
    {
      static const std::regex mesh_file(R"(^(\s*set Mesh file\s*=\s*)(\S.*?)\s*$)");
      const auto              folder = std::filesystem::absolute(scene_file).parent_path();
      std::istringstream      in(printed);
      std::ostringstream      out;
      std::smatch             m;
      for (std::string line; std::getline(in, line);)
        {
          if (std::regex_match(line, m, mesh_file) && std::filesystem::path(m[2].str()).is_relative())
            line = m[1].str() + (folder / m[2].str()).lexically_normal().string();
          out << line << '\n';
        }
      return out.str();
    }

    /**
     * parameters.prm, and the input as given, byte for byte, beside it (a
     * resumed run keeps the original's). Rank 0. A file that cannot be
     * written is a warning: returns false then.
     */
    bool write_inputs(const CommandLine &cl, const ParameterHandler &prm, const std::string &dir,
                      const bool resuming)
    {
      try
        {
          std::ostringstream parameters;
          prm.print_parameters(parameters, ParameterHandler::ShortPRM);
          write_file_atomically(dir + "/parameters.prm", [&](std::ostream &o) {
            o << with_absolute_paths(parameters.str(), cl.scene_file);
          });
          const auto extension = std::filesystem::path(cl.scene_file).extension().string();
          if (!resuming)
            write_file_atomically(dir + "/input" + (extension == ".json" ? ".json" : ".prm"),
                                  [&](std::ostream &o) { o << std::ifstream(cl.scene_file).rdbuf(); });
          return true;
        }
      catch (const OutputError &e)
        {
          std::cerr << "dualcontact: warning: " << e.what() << "\n";
          return false;
        }
    }

    /**
     * A stamp surface that is not a number somewhere on the contact surface
     * (an expression undefined there) would pass as "out of reach" and give
     * a wrong answer in silence: refuse it. Every rank holds every point.
     */
    void check_stamp_surface(const ContactConstraint &c, const Stamp &stamp,
                             const EntryLocator &locate)
    {
      unsigned int bad = 0;
      for (unsigned int k = 0; k < c.gap.size(); ++k)
        bad += !std::isfinite(c.gap[k]) || !std::isfinite(c.direction[k].norm());
      if (bad > 0)
        throw entry_error(locate, stamp.defining_entry(),
                          "the stamp's surface is not a finite number at " + std::to_string(bad) +
                            " of the " + std::to_string(c.gap.size()) +
                            " contact points; it must be defined over the whole contact surface");
    }

    /**
     * summary.json and the result files: the run's record, then every
     * postprocessor. A result file that cannot be written (a full disk) is
     * a warning: the summary, written last, still records the answer and
     * what is missing. Returns the lines for the screen.
     */
    std::vector<std::string> write_results(const RunContext &context, const CommandLine &cl,
                                           bool &output_complete)
    {
      Summary          summary;
      const BuildInfo &build = build_info();
      for (const auto &[key, value] :
           {std::pair<const char *, std::string>{"version", build.version},
            {"git_revision", build.git_revision},
            {"dealii_version", build.dealii_version},
            {"trilinos_version", build.trilinos_version},
            {"command_line", cl.invocation},
            {"scene_file", std::filesystem::absolute(cl.scene_file).string()}})
        summary.add(key, value);
      std::vector<std::string> lines;
      for (const auto &postprocessor : make_postprocessors())
        try
          {
            for (const auto &line : postprocessor->execute(context, summary))
              lines.push_back(line);
          }
        catch (const OutputError &e)
          {
            summary.warn("output_incomplete", e.what());
            lines.push_back(std::string("warning: ") + e.what());
            output_complete = false;
          }
      if (context.root)
        try
          {
            write_file_atomically(context.directory + "/summary.json",
                                  [&](std::ostream &o) { summary.write_json(o); });
          }
        catch (const OutputError &e)
          {
            lines.push_back(std::string("warning: ") + e.what());
            output_complete = false;
          }
      return lines;
    }

    /** The exit status, with its message on the error stream (rank 0). */
    int exit_status(const RunOutcome &outcome, const std::string &dir, const bool root,
                    const bool output_complete)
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
      if (!output_complete)
        {
          out << "dualcontact: error: converged, but a result file could not be written "
                 "(see the warnings above; the files present are whole)\n";
          return ExitCode::output_failed;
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
    // A library's exit() in the middle of the run still leaves a summary.
    const LibraryExitRecord    library_exit_record(root ? dir : "", cl);
    std::optional<ScreenLog>   log;
    // Read before anything is written, so that a run that cannot resume leaves the directory as it was.
    const bool                resuming = !cl.resume_directory.empty();
    require(!resuming || !scene.loading.sweep.active(), locate, "Loading/Sweep/Quantity",
            "a sweep does not resume (--resume): sweep.csv holds the points solved; run the "
            "rest as a sweep of their own");
    std::optional<Checkpoint> checkpoint;
    if (resuming)
      checkpoint = read_checkpoint(dir + "/" + checkpoint_file_name());
    if (root)
      log.emplace(dir + "/log.txt", resuming);
    out << version_line() << ", " << dealii::Utilities::MPI::n_mpi_processes(comm)
        << " MPI rank(s)\n";
    bool output_complete = !root || write_inputs(cl, prm, dir, resuming);

    // Timings of every part; local to this rank, so no part's timer is collective.
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    const auto          stamp  = make_stamp(scene.stamp);
    const auto          engine = make_engine({scene, cl.scene_file, *stamp, comm, locate, timer});
    check_stamp_surface(engine->constraint_at(scene.loading.depth), *stamp, locate);
    out << "dualcontact: " << cl.scene_file << " -> " << dir << "/\n"
        << "  " << engine->describe() << ", " << algorithm_choices.name(scene.contact.algorithm)
        << " iteration, " << condition_choices.name(scene.contact.condition)
        << " condition, stamp " << scene.stamp.shape << ", depth "
        << format_number(scene.loading.sweep.active() ? at_first_point(scene).loading.depth : scene.loading.depth)
        << "\n  scheme " << scene.solver.scheme
        << (scene.solver.scheme_is_automatic ? " (Solver/Scheme = automatic: the fastest for this scene)" : "")
        << std::endl;
    if (checkpoint)
      out << "  resuming from " << checkpoint_file_name() << " at iteration " << checkpoint->iteration
          << ", depth " << format_number(checkpoint->depth) << std::endl;
    // A sweep changes the load of this copy from point to point; the solve reads it.
    SceneParameters current = at_first_point(scene);
    ContactSolve solve(current, *engine, *stamp, dir, root, std::cout, checkpoint);
    const NestedStartContext nested{cl.scene_file, *stamp, comm, locate, std::cout, root};
    if (nested_start_applies(current) && !checkpoint)
      solve.guess_first_contact(nested_start(nested, current));
    if (scene.loading.sweep.active())
      run_sweep({solve, current, *engine, *stamp, dir, root, comm, timer});
    else
      solve.run(timer);
    // A converged run needs no checkpoint; one left would resume a finished run.
    if (root && solve.outcome.result.converged)
      std::filesystem::remove(dir + "/" + checkpoint_file_name());
    solve.outcome.started = started;

    const SurfaceState state = solve.final_state();
    const RunContext   context{current,         *engine, *stamp, state, solve.final_constraint(),
                               solve.outcome,   dir,     root,   comm};
    const std::vector<std::string> lines = write_results(context, cl, output_complete);

    const IterationResult &result = solve.outcome.result;
    if (current.loading.mode != LoadingMode::depth)
      out << "  depth found " << format_number(solve.outcome.depth) << " after "
          << solve.outcome.load_steps << " load steps\n";
    out << "  " << (result.converged ? "converged" : "NOT converged") << " after "
        << solve.outcome.iterations << " iterations (" << result.stop_reason << ")";
    if (solve.outcome.step > 0) // the schemes without a step (CG, active set) have none to show
      out << ", step rho = " << format_number(solve.outcome.step, 4);
    out << "\n";
    for (const auto &line : lines)
      out << "  " << line << "\n";
    std::cout.flush();
    // Files are written on rank 0 (and FEM pieces on every rank): one verdict for all.
    output_complete = dealii::Utilities::MPI::min(int(output_complete && solve.outcome.files_complete),
                                                  comm) == 1;
    return exit_status(solve.outcome, dir, root, output_complete);
  }
} // namespace dualcontact
