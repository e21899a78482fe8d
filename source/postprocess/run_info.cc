#include <dualcontact/postprocess/postprocessor.h>

#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <fstream>

namespace dualcontact
{
  namespace
  {
    /** A "Key:   N kB" line of a /proc file, in MB (0 where there is none). */
    double proc_megabytes(const char *file, const std::string &key)
    {
      std::ifstream in(file);
      std::string   line;
      while (std::getline(in, line))
        if (line.rfind(key, 0) == 0)
          return std::stod(line.substr(key.size())) / 1024.;
      return 0;
    }

    std::string glibc_tunables()
    {
      const char *value = std::getenv("GLIBC_TUNABLES");
      return value != nullptr ? value : "";
    }

    /** What was run and what it cost: choices, counts, timings, memory. */
    class RunInfo : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"mpi_ranks", "run", "count", "MPI processes"},
          {"glibc_tunables", "run", "text", "GLIBC_TUNABLES as the run had it (the dualcontact command adds glibc.malloc.hugetlb=1)"},
          {"engine", "run", "text", "half-space or fem"},
          {"body", "run", "text", "Body/Model"},
          {"algorithm", "run", "text", "primal (on the pressure) or dual (on the normal displacement)"},
          {"condition", "run", "text", "the non-penetration condition (4.1): normal gap or linearized"},
          {"law", "run", "text", "the contact law: frictionless, coulomb or tresca"},
          {"scheme", "run", "text", "the iteration scheme (Solver/Scheme)"},
          {"stamp", "run", "text", "Stamp/Shape"},
          {"loading", "run", "text", "depth, force or mean gap control"},
          {"contact_points", "mesh", "count", "surface points the iteration works on (grid cells or S_c nodes)"},
          {"converged", "solver", "bool", "whether the stopping rule was met"},
          {"stop_reason", "solver", "text", "the stopping rule that ended the run, or what stopped it"},
          {"iterations", "solver", "count", "iterations, over all load and rolling steps"},
          {"nested_start_iterations", "solver", "text", "the nested start's coarser solves, coarsest first: their iterations (not in iterations)"},
          {"nested_start_contact_nodes", "solver", "text", "the nested start's coarser solves, coarsest first: their contact nodes"},
          {"load_steps", "solver", "count", "load steps (force control: depth updates)"},
          {"step_size", "solver", "[S/L] or [L/S]", "the step rho used: [S/L] primal, [L/S] dual"},
          {"operator_applications", "solver", "count", "applications of the body's Green's operator (FEM: elastic solves through the surface operator)"},
          {"depth", "solution", "[L]", "the indentation delta (found by force control)"},
          {"seconds_per_application", "timings", "[s]", "one application of the Green's operator"},
          {"contact_solve_seconds", "timings", "[s]", "the contact iteration, setup excluded"},
          {"wall_seconds", "timings", "[s]", "the whole run"},
          {"peak_memory_mb", "timings", "[MB]", "the largest resident memory of rank 0"},
          {"huge_page_mb", "timings", "[MB]", "rank 0's memory on transparent huge pages at the end"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const auto        &scene = context.scene;
        const auto        &out   = context.outcome;
        SurfaceOperator   &body  = context.engine.body();
        summary.add("engine", context.engine.name());
        summary.add("body", scene.body.model);
        summary.add("algorithm", algorithm_choices.name(scene.contact.algorithm));
        summary.add("condition", condition_choices.name(scene.contact.condition));
        summary.add("law", scene.contact.law_name);
        summary.add("scheme", scene.solver.scheme);
        summary.add("stamp", scene.stamp.shape);
        summary.add("loading", loading_mode_choices.name(scene.loading.mode));
        summary.add("converged", out.result.converged);
        summary.add("stop_reason", out.result.stop_reason);
        summary.add("iterations", long(out.iterations));
        summary.add("load_steps", long(out.load_steps));
        if (!out.nested_levels.empty())
          {
            std::string iterations, nodes;
            for (const auto &[n, its] : out.nested_levels)
              {
                iterations += (iterations.empty() ? "" : ", ") + std::to_string(its);
                nodes += (nodes.empty() ? "" : ", ") + std::to_string(n);
              }
            summary.add("nested_start_iterations", iterations);
            summary.add("nested_start_contact_nodes", nodes);
          }
        summary.add("depth", out.depth);
        summary.add("step_size", out.step);
        summary.add("contact_points", long(body.n_points()));
        summary.add("operator_applications", long(body.n_applications));
        summary.add("seconds_per_application",
                    body.n_applications ? body.application_seconds / body.n_applications : 0.);
        context.engine.output().add_to_summary(summary);
        const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - out.started).count();
        summary.add("peak_memory_mb", proc_megabytes("/proc/self/status", "VmHWM:"));
        summary.add("huge_page_mb", proc_megabytes("/proc/self/smaps_rollup", "AnonHugePages:"));
        summary.add("wall_seconds", wall);
        summary.add("contact_solve_seconds", out.contact_solve_seconds);
        summary.add("glibc_tunables", glibc_tunables());
        summary.add("mpi_ranks", long(dealii::Utilities::MPI::n_mpi_processes(context.communicator)));
        if (!scene.output.print_timings)
          return {};
        return {"wall time " + format_number(wall, 3) + " s; " + context.engine.output().timing_line()};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_run_info()
  {
    return std::make_unique<RunInfo>();
  }
} // namespace dualcontact
