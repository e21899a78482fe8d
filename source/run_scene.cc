#include <dualcontact/contact_condition.h>
#include <dualcontact/halfspace_operator.h>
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

    ContactMeasures measure(const SurfaceGrid &grid, const SurfaceState &state,
                            const ContactConstraint &constraint)
    {
      ContactMeasures m;
      m.max_penetration = -std::numeric_limits<double>::infinity();
      for (unsigned int k = 0; k < grid.n_cells(); ++k)
        {
          const double p = state.pressure[k];
          m.total_force += p * constraint.direction[k][2] * grid.cell_area();
          m.max_pressure = std::max(m.max_pressure, -p);
          if (state.contact[k] > 0.5)
            {
              m.contact_area += grid.cell_area();
              m.max_penetration =
                std::max(m.max_penetration, state.displacement[k] - constraint.gap[k]);
            }
        }
      if (m.contact_area == 0)
        m.max_penetration = 0;
      m.centre_pressure = 0. - grid.sample(state.pressure, 0., 0.);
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
                const ParameterHandler &prm, MPI_Comm comm)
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
                                             locate_entry(cl.scene_file, "Output/Directory") +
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
    const SurfaceGrid grid(scene.body.grid_side, scene.body.grid_cells);
    const auto        stamp = make_stamp(scene.stamp);
    std::vector<Point<2>> points(grid.n_cells());
    for (unsigned int k = 0; k < grid.n_cells(); ++k)
      points[k] = grid.centre(k);

    const bool use_fft = scene.body.influence_application == "fft" ||
                         (scene.body.influence_application == "automatic" &&
                          grid.cells_per_side() > 8);
    const std::string &condition = scene.contact.condition;
    double             depth     = scene.loading.depth;
    ContactConstraint  constraint = make_contact_constraint(points, *stamp, depth, condition);
    HalfSpaceOperator  body(grid, scene.material.shear_modulus,
                            scene.material.poisson_ratio, constraint, use_fft);
    auto problem = make_contact_problem(scene.contact.algorithm, body, constraint.gap);

    IterationSettings settings;
    settings.step = scene.solver.step_size;
    if (scene.solver.step_size_meaning == "fraction of stable limit")
      settings.step *= stable_step_limit(*problem);
    settings.stopping_rule     = scene.solver.stopping_rule;
    settings.tolerance         = scene.solver.tolerance;
    settings.max_iterations    = scene.solver.max_iterations;
    settings.divergence_factor = scene.solver.divergence_factor;

    // --- Profiles along the diameter y = 0 --------------------------------
    const double E_star =
      ClosedForms::contact_modulus(scene.material.shear_modulus, scene.material.poisson_ratio);
    const double R = stamp->hertz_radius();
    auto profile_columns = [&](const SurfaceState &state) {
      const auto          u = body.displacement(state.pressure);
      std::vector<double> x, p, ux, uy, uz, gap;
      for (unsigned int i = 0; i < grid.cells_per_side(); ++i)
        {
          const double xi = grid.centre(grid.index(i, 0))[0];
          x.push_back(xi);
          p.push_back(0. - grid.sample(state.pressure, xi, 0.));
          ux.push_back(grid.sample(u[0], xi, 0.));
          uy.push_back(grid.sample(u[1], xi, 0.));
          uz.push_back(grid.sample(u[2], xi, 0.));
          gap.push_back(grid.sample(constraint.gap, xi, 0.));
        }
      return Columns{{"x", x}, {"pressure", p}, {"u_x", ux}, {"u_y", uy},
                     {"u_z", uz}, {"gap", gap}};
    };

    std::unique_ptr<HistoryWriter> history;
    if (root)
      history = std::make_unique<HistoryWriter>(dir + "/history.csv");
    unsigned int load_step = 1, next_iteration = 0;
    auto observe = [&](const IterationRecord &rec, const SurfaceState &state) {
      if (!root)
        return;
      history->write(rec, load_step, depth, 0. - grid.sample(state.pressure, 0., 0.));
      const auto &wanted = scene.output.profile_iterations;
      if (std::find(wanted.begin(), wanted.end(), rec.iteration) != wanted.end())
        {
          std::ostringstream name;
          name << dir << "/profile_iteration_" << std::setw(4) << std::setfill('0')
               << rec.iteration << ".csv";
          write_csv(name.str(), profile_columns(state));
        }
    };

    Vector<double> x;
    problem->initial_iterate(scene.solver.initial_pressure, x);

    auto solve_at_depth = [&](const double d, const unsigned int step) {
      depth     = d;
      load_step = step;
      constraint = make_contact_constraint(points, *stamp, depth, condition);
      body.set_directions(constraint.direction);
      problem->set_gap(constraint.gap);
      // The dual iterate must stay admissible when the stamp moves.
      const Vector<double> &bound = problem->bound();
      for (unsigned int k = 0; k < x.size(); ++k)
        x[k] = std::min(x[k], bound[k]);
      const IterationResult r =
        run_projected_iteration(*problem, x, settings, observe, next_iteration);
      next_iteration += r.iterations + 1;
      return DepthSolve{measure(grid, problem->state(), constraint).total_force, r};
    };

    IterationResult    result;
    ForceControlResult force_control;
    std::string        failure;
    try
      {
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

    // --- Results ------------------------------------------------------------
    const SurfaceState   &state = problem->state();
    const ContactMeasures m     = measure(grid, state, constraint);
    const double          contact_radius = std::sqrt(m.contact_area / M_PI);
    const double          wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    Summary summary;
    summary.add("engine", std::string("half-space"));
    summary.add("algorithm", scene.contact.algorithm);
    summary.add("condition", condition);
    summary.add("stamp", scene.stamp.shape);
    summary.add("loading", scene.loading.mode);
    summary.add("converged", result.converged);
    summary.add("stop_reason", result.stop_reason);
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
    summary.add("grid_cells_per_side", long(grid.cells_per_side()));
    summary.add("grid_side", grid.side());
    summary.add("influence_application", std::string(use_fft ? "fft" : "dense"));
    summary.add("operator_applications", long(body.n_applications));
    summary.add("seconds_per_application",
                body.n_applications ? body.application_seconds / body.n_applications : 0.);
    summary.add("cg_iterations", long(body.cg_iterations));
    summary.add("operator_memory_mb", body.influence().memory_consumption() / 1048576.);
    summary.add("peak_memory_mb", peak_memory_mb());
    summary.add("wall_seconds", wall);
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

    if (root)
      {
        write_file_atomically(dir + "/summary.json",
                              [&](std::ostream &o) { summary.write_json(o); });
        Columns columns = profile_columns(state);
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
        write_csv(dir + "/profile_final.csv", columns);
        if (scene.output.write_vtu)
          {
            const auto     u = body.displacement(state.pressure);
            Vector<double> magnitude = state.pressure;
            for (auto &v : magnitude)
              v = 0. - v;
            write_surface_vtu(dir + "/surface.vtu", grid,
                              {{"pressure", &magnitude}, {"u_x", &u[0]}, {"u_y", &u[1]},
                               {"u_z", &u[2]}, {"gap", &constraint.gap},
                               {"contact", &state.contact}});
          }
      }

    // --- Screen -----------------------------------------------------------
    out << "dualcontact: " << cl.scene_file << " -> " << dir << "/\n"
        << "  half-space, " << grid.cells_per_side() << " x " << grid.cells_per_side()
        << " cells, " << scene.contact.algorithm << " iteration, " << condition
        << " condition, stamp " << scene.stamp.shape << ", depth " << fixed(depth) << "\n"
        << "  " << (result.converged ? "converged" : "NOT converged") << " after "
        << (next_iteration > 0 ? next_iteration - 1 : 0) << " iterations ("
        << result.stop_reason << "), step rho = " << fixed(settings.step, 4) << "\n";
    if (m.contact_area == 0)
      out << "  the stamp does not touch the surface: no contact, zero force\n";
    else
      {
        out << "  total force    " << std::setw(12) << fixed(m.total_force);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.total_force);
        out << "\n  max pressure   " << std::setw(12) << fixed(m.max_pressure);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.max_pressure);
        out << "\n  contact radius " << std::setw(12) << fixed(contact_radius);
        if (R > 0)
          out << "   Hertz " << std::setw(12) << fixed(hertz.contact_radius);
        out << "\n";
        if (R > 0 && scene.stamp.shape == "sphere")
          out << "  (Hertz is the paraboloid approximation of the sphere)\n";
      }
    if (scene.output.print_timings)
      out << "  wall time " << fixed(wall, 3) << " s, " << body.n_applications
          << " operator applications of " << fixed(1e3 * body.application_seconds / std::max(1u, body.n_applications), 3)
          << " ms each\n";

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
