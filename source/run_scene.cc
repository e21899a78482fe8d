#include <dualcontact/contact_engine.h>
#include <dualcontact/hertz.h>
#include <dualcontact/input_error.h>
#include <dualcontact/load_control.h>
#include <dualcontact/output_files.h>
#include <dualcontact/run_scene.h>
#include <dualcontact/stamp.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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
    double peak_memory_mb()
    {
      std::ifstream in("/proc/self/status");
      std::string   line;
      while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0)
          return std::stod(line.substr(6)) / 1024.;
      return 0;
    }

    /** Everything the results need about the final (or an intermediate) state. */
    struct ContactMeasures
    {
      double total_force = 0; ///< x3 component of the resultant on the body
      double max_pressure = 0;
      double centre_pressure = 0;
      double contact_area = 0;
      double max_penetration = 0; ///< max (c . u - g) where in contact
    };

    ContactMeasures measure(const SurfaceState &state, const ContactConstraint &constraint,
                            const Vector<double> &areas, const double symmetry)
    {
      ContactMeasures m;
      m.max_penetration = -std::numeric_limits<double>::infinity();
      for (unsigned int k = 0; k < state.pressure.size(); ++k)
        {
          const double p = state.pressure[k];
          m.total_force += symmetry * p * constraint.direction[k][2] * areas[k];
          m.max_pressure = std::max(m.max_pressure, -p);
          if (state.contact[k] > 0.5)
            {
              m.contact_area += symmetry * areas[k];
              m.max_penetration =
                std::max(m.max_penetration, state.displacement[k] - constraint.gap[k]);
            }
        }
      if (m.contact_area == 0)
        m.max_penetration = 0;
      return m;
    }

    std::string fixed(const double v, const int digits = 6)
    {
      std::ostringstream s;
      s << std::setprecision(digits) << v;
      return s.str();
    }
  } // namespace

  int run_scene(const CommandLine &cl, const SceneParameters &scene,
                const ParameterHandler &prm, const EntryLocator &locate, MPI_Comm comm)
  {
    const auto start = std::chrono::steady_clock::now();
    const bool root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    dealii::ConditionalOStream out(std::cout, root);

    // The output directory is checked on one rank; every rank learns the verdict.
    const std::string dir = output_directory(cl, scene);
    std::string       problem_with_directory;
    if (root)
      try
        {
          prepare_output_directory(dir, !cl.output_directory.empty() ?
                                          "--output" :
                                          (!scene.output.directory.empty() ?
                                             locate("Output/Directory") +
                                               ": entry 'Output/Directory'" :
                                             cl.scene_file));
        }
      catch (const InputError &e)
        {
          problem_with_directory = e.what();
        }
    problem_with_directory = dealii::Utilities::MPI::broadcast(comm, problem_with_directory);
    if (!problem_with_directory.empty())
      throw InputError(problem_with_directory);

    if (root)
      write_file_atomically(dir + "/parameters.prm", [&](std::ostream &o) {
        prm.print_parameters(o, ParameterHandler::ShortPRM);
      });

    // --- The discrete problem -------------------------------------------
    const auto  stamp  = make_stamp(scene.stamp);
    const auto  engine = scene.body.model == "half-space" ?
                           make_halfspace_engine(scene, *stamp) :
                           make_fem_engine(scene, cl.scene_file, *stamp, comm, locate);
    SurfaceOperator  &body       = engine->body();
    double            depth      = scene.loading.depth;
    ContactConstraint constraint = engine->constraint_at(depth);
    auto problem = make_contact_problem(scene.contact.algorithm, body, constraint.gap);

    IterationSettings settings;
    settings.step = scene.solver.step_size;
    settings.stopping_rule     = scene.solver.stopping_rule;
    settings.tolerance         = scene.solver.tolerance;
    settings.relative_tolerance = scene.solver.tolerance_meaning == "relative";
    settings.max_iterations    = scene.solver.max_iterations;
    settings.divergence_factor = scene.solver.divergence_factor;
    settings.scheme            = scene.solver.scheme;

    const double E_star =
      ClosedForms::contact_modulus(scene.material.shear_modulus, scene.material.poisson_ratio);
    // Hertz applies with the radius of the curved partner: the stamp's, or
    // the body's when a hemisphere is pressed onto a rigid flat.
    // In plane strain the "area" is a length and Hertz's point contact does
    // not apply: no comparison is printed.
    const bool   plane_strain = scene.body.model != "half-space" && scene.body.fe.dimension == 2;
    const double R = plane_strain ? 0. :
                     (scene.body.model == "hemisphere" && scene.stamp.shape == "plane") ?
                                    scene.body.fe.hemisphere_radius :
                                    stamp->hertz_radius();

    std::unique_ptr<HistoryWriter> history;
    if (root)
      history = std::make_unique<HistoryWriter>(dir + "/history.csv");
    unsigned int load_step = 1, next_iteration = 0;
    auto observe = [&](const IterationRecord &rec, const SurfaceState &state) {
      const auto &wanted = scene.output.profile_iterations;
      const bool  profile_wanted =
        std::find(wanted.begin(), wanted.end(), rec.iteration) != wanted.end();
      // Profiles may need an operator application: every rank takes part.
      Columns columns;
      if (profile_wanted)
        columns = engine->profile(state, constraint);
      if (!root)
        return;
      history->write(rec, load_step, depth, 0. - engine->at_centre(state.pressure));
      if (profile_wanted)
        {
          std::ostringstream name;
          name << dir << "/profile_iteration_" << std::setw(4) << std::setfill('0')
               << rec.iteration << ".csv";
          write_csv(name.str(), columns);
        }
    };

    Vector<double> x;
    problem->initial_iterate(scene.solver.initial_pressure, x);

    auto solve_at_depth = [&](const double d, const unsigned int step) {
      depth      = d;
      load_step  = step;
      constraint = engine->constraint_at(depth);
      problem->set_gap(constraint.gap);
      // The dual iterate must stay admissible when the stamp moves.
      const Vector<double> &bound = problem->bound();
      for (unsigned int k = 0; k < x.size(); ++k)
        x[k] = std::min(x[k], bound[k]);
      const IterationResult r =
        run_projected_iteration(*problem, x, settings, observe, next_iteration);
      next_iteration += r.iterations + 1;
      return DepthSolve{measure(problem->state(), constraint, body.point_areas(),
                                engine->symmetry_factor()).total_force,
                        r};
    };

    IterationResult    result;
    ForceControlResult force_control;
    std::string        failure;
    const auto         solve_start = std::chrono::steady_clock::now();
    try
      {
        // The step-size estimate solves too: inside, so a failed solve is reported.
        if (scene.solver.step_size_meaning == "fraction of stable limit")
          settings.step *= stable_step_limit(*problem) * (settings.scheme == "accelerated" ? 0.5 : 1.);
        if (scene.loading.mode == "force")
          {
            force_control = find_depth_for_force(scene.loading.force,
                                                 scene.loading.force_tolerance,
                                                 scene.loading.max_load_steps,
                                                 scene.loading.depth, solve_at_depth);
            result = force_control.last;
            if (result.converged && !force_control.converged)
              {
                result.converged   = false;
                result.stop_reason = "load step cap: the force did not reach its target";
              }
          }
        else
          result = solve_at_depth(depth, 1).iteration;
      }
    catch (const LinearSolverFailure &e)
      {
        failure            = e.what();
        result.converged   = false;
        result.stop_reason = std::string("linear solver failed: ") + e.what();
      }

    const double contact_solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();

    // --- Results ------------------------------------------------------------
    // A solve can fail before the first state exists: report zeros then.
    SurfaceState state = problem->state();
    if (state.pressure.size() != body.n_points())
      for (auto *v : {&state.pressure, &state.displacement, &state.contact})
        v->reinit(body.n_points());
    ContactMeasures       m     = measure(state, constraint, body.point_areas(),
                                          engine->symmetry_factor());
    m.centre_pressure           = 0. - engine->at_centre(state.pressure);
    // The radius of the circle with the contact's area; in 2d the half-width.
    const double contact_radius =
      plane_strain ? 0.5 * m.contact_area : std::sqrt(m.contact_area / M_PI);
    const double          wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // An absolute eps that is large against the pressure's own scale (a
    // scene in other units, a tiny load) stops the run before the pressure
    // settles: say so rather than let "converged" stand alone.
    std::string tolerance_warning;
    {
      const double scale = scene.solver.stopping_rule == "local" ? state.pressure.linfty_norm() :
                                                                   state.pressure.l1_norm();
      if (!settings.relative_tolerance && result.converged && scale > 0 &&
          settings.tolerance > 1e-3 * scale)
        {
          std::ostringstream w;
          w << "Solver/Tolerance = " << settings.tolerance << " is "
            << settings.tolerance / scale << " times the pressure's own scale " << scale
            << " (" << (scene.solver.stopping_rule == "local" ? "max |p|" : "||p||")
            << "): the run may have stopped before the pressure settled; lower it, or set "
               "Solver/Tolerance meaning = relative";
          tolerance_warning = w.str();
        }
    }

    Summary summary;
    summary.add("engine", engine->name());
    summary.add("body", scene.body.model);
    summary.add("algorithm", scene.contact.algorithm);
    summary.add("condition", scene.contact.condition);
    summary.add("stamp", scene.stamp.shape);
    summary.add("loading", scene.loading.mode);
    summary.add("converged", result.converged);
    summary.add("stop_reason", result.stop_reason);
    if (!tolerance_warning.empty())
      summary.add("warning", tolerance_warning);
    summary.add("iterations", long(next_iteration > 0 ? next_iteration - 1 : 0));
    summary.add("load_steps", long(load_step));
    summary.add("depth", depth);
    summary.add("total_force", m.total_force);
    summary.add("max_pressure", m.max_pressure);
    summary.add("centre_pressure", m.centre_pressure);
    summary.add("contact_area", m.contact_area);
    summary.add("contact_radius", contact_radius);
    summary.add("in_contact", m.contact_area > 0);
    summary.add("max_penetration", m.max_penetration);
    summary.add("step_size", settings.step);
    summary.add("contact_points", long(body.n_points()));
    summary.add("operator_applications", long(body.n_applications));
    summary.add("seconds_per_application",
                body.n_applications ? body.application_seconds / body.n_applications : 0.);
    engine->add_to_summary(summary);
    summary.add("peak_memory_mb", peak_memory_mb());
    summary.add("wall_seconds", wall);
    summary.add("contact_solve_seconds", contact_solve_seconds);
    summary.add("mpi_ranks", long(dealii::Utilities::MPI::n_mpi_processes(comm)));

    const bool hertzian = (R > 0 && m.contact_area > 0);
    ClosedForms::Hertz hertz{};
    if (R > 0)
      {
        // Prescribed force: compare with Hertz at that force, not at the depth found.
        hertz = scene.loading.mode == "force" ?
                  ClosedForms::hertz_from_force(R, scene.loading.force, E_star) :
                  ClosedForms::hertz_from_depth(R, depth, E_star);
        summary.add("hertz_depth", hertz.depth);
        summary.add("hertz_contact_radius", hertz.contact_radius);
        summary.add("hertz_total_force", hertz.total_force);
        summary.add("hertz_max_pressure", hertz.max_pressure);
        if (hertzian)
          {
            summary.add("error_total_force", m.total_force / hertz.total_force - 1);
            summary.add("error_max_pressure", m.max_pressure / hertz.max_pressure - 1);
            summary.add("error_contact_radius", contact_radius / hertz.contact_radius - 1);
          }
      }
    if (scene.stamp.shape == "flat punch")
      summary.add("closed_form_total_force",
                  ClosedForms::flat_punch_force(scene.stamp.radius, depth, E_star));

    // Profiles and fields may need collective work: all ranks call them.
    Columns columns = engine->profile(state, constraint);
    if (R > 0)
      {
        std::vector<double> hp, hu;
        for (const double xi : columns[0].second)
          {
            hp.push_back(hertz.pressure(std::abs(xi)));
            hu.push_back(hertz.displacement(std::abs(xi), E_star));
          }
        columns.emplace_back("hertz_pressure", hp);
        columns.emplace_back("hertz_u_z", hu);
      }
    if (scene.output.write_vtu && failure.empty() && (engine->name() == "fem" || root))
      engine->write_fields(dir, state, constraint);
    if (root)
      {
        write_file_atomically(dir + "/summary.json",
                              [&](std::ostream &o) { summary.write_json(o); });
        write_csv(dir + "/profile_final.csv", columns);
      }

    // --- Screen -----------------------------------------------------------
    out << "dualcontact: " << cl.scene_file << " -> " << dir << "/\n"
        << "  " << engine->describe() << ", " << scene.contact.algorithm << " iteration, "
        << scene.contact.condition
        << " condition, stamp " << scene.stamp.shape << ", depth " << fixed(depth) << "\n"
        << "  " << (result.converged ? "converged" : "NOT converged") << " after "
        << (next_iteration > 0 ? next_iteration - 1 : 0) << " iterations ("
        << result.stop_reason << "), step rho = " << fixed(settings.step, 4) << "\n";
    if (!failure.empty())
      ;
    else if (m.contact_area == 0)
      out << "  the stamp does not touch the surface: no contact, zero force\n";
    else
      {
        out << "  total force    " << std::setw(12) << fixed(m.total_force);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.total_force);
        out << "\n  max pressure   " << std::setw(12) << fixed(m.max_pressure);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.max_pressure);
        out << (plane_strain ? "\n  half-width     " : "\n  contact radius ") << std::setw(12)
            << fixed(contact_radius);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.contact_radius);
        out << "\n";
        if (R > 0 && scene.stamp.shape == "sphere" && scene.body.model == "half-space")
          out << "  (Hertz is the paraboloid approximation of the sphere)\n";
      }
    if (!tolerance_warning.empty())
      out << "  warning: " << tolerance_warning << "\n";
    if (scene.output.print_timings)
      out << "  wall time " << fixed(wall, 3) << " s; " << engine->timing_line() << "\n";

    if (!failure.empty())
      {
        out << "dualcontact: error: " << result.stop_reason << "\n";
        return ExitCode::linear_solver_failed;
      }
    if (result.diverged)
      {
        out << "dualcontact: error: the iteration " << result.stop_reason
            << " (try a smaller Solver/Step size); the history so far is in "
            << dir << "/history.csv\n";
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
} // namespace dualcontact
