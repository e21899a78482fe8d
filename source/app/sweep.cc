#include <dualcontact/app/sweep.h>
#include <dualcontact/output/files.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** What the answer postprocessors say of @p state, the one just solved: its numbers. */
    std::vector<std::pair<std::string, double>> measure(const SweepRun &run, const SurfaceState &state)
    {
      const RunContext   context{run.scene, run.engine,    run.stamp, state,
                                 run.solve.final_constraint(),         run.solve.outcome,
                                 run.directory,                        run.root,
                                 run.communicator};
      Summary scratch;
      for (const auto &postprocessor : make_answer_postprocessors())
        postprocessor->execute(context, scratch);
      // The depth as summary.json's solution section has it (reached, under force control).
      std::vector<std::pair<std::string, double>> numbers{{"depth", run.solve.outcome.depth}};
      for (const auto &[key, value] : scratch.items())
        if (const double *x = std::get_if<double>(&value))
          numbers.emplace_back(key, *x);
        else if (const long *n = std::get_if<long>(&value))
          numbers.emplace_back(key, double(*n));
      return numbers;
    }

    double find(const std::vector<std::pair<std::string, double>> &numbers, const std::string &key)
    {
      for (const auto &[k, v] : numbers)
        if (k == key)
          return v;
      return std::nan("");
    }

    /** The value a point was solved at: the list's, or free rolling's creepage found. */
    double solved_value(const SweepValue &given,
                        const std::vector<std::pair<std::string, double>> &numbers)
    {
      return given.free_rolling ? find(numbers, "longitudinal_creepage") : given.value;
    }

    std::string describe(const SweepParameters &sweep, const unsigned int p)
    {
      const SweepValue &v = sweep.values[p];
      std::ostringstream line;
      line << "sweep point " << p + 1 << " of " << sweep.values.size() << ": "
           << sweep.swept_entry() << " = ";
      if (v.free_rolling)
        line << "free (the creepage with F_x = 0)";
      else
        line << format_number(v.value);
      return line.str();
    }
  } // namespace

  SceneParameters at_first_point(const SceneParameters &scene)
  {
    SceneParameters first = scene;
    if (scene.loading.sweep.active())
      {
        apply_sweep_point(first.loading, 0);
        first.output.checkpoint_interval = -1;
      }
    return first;
  }

  void run_sweep(const SweepRun &run)
  {
    const SweepParameters &sweep   = run.scene.loading.sweep;
    RunOutcome            &outcome = run.solve.outcome;
    for (unsigned int p = 0; p < sweep.values.size(); ++p)
      {
        apply_sweep_point(run.scene.loading, p);
        if (run.root)
          std::cout << "  " << describe(sweep, p) << std::endl;
        const unsigned int before = p == 0 ? 0 : outcome.iterations;
        const unsigned int rolled = outcome.rolling_steps;
        run.solve.run(run.timer);
        if (!outcome.result.converged || !outcome.failure.empty())
          return; // the point's answer is not one: the run reports why
        SweepPoint point;
        const SurfaceState state = run.solve.final_state(); // the rolling slip computed once
        point.measures     = measure(run, state);
        point.free_rolling = sweep.values[p].free_rolling;
        point.value        = solved_value(sweep.values[p], point.measures);
        point.iterations   = outcome.iterations - before;
        // The run counts its rolling steps over all points; a row, its own.
        for (auto &[key, value] : point.measures)
          if (key == "rolling_steps")
            value -= rolled;
        // The last point's fields are the run's final ones.
        const bool last = p + 1 == sweep.values.size();
        if (!last && run.scene.output.write_vtu && (run.root || run.engine.output().fields_on_every_rank()))
          try
            {
              point.field_file = run.engine.output().write_fields(run.directory, state,
                                                         run.solve.final_constraint(),
                                                         field_label_of_sweep_point(p + 1));
            }
          catch (const OutputError &e)
            {
              outcome.files_complete = false;
              outcome.warnings.push_back({"output_incomplete", e.what()});
            }
        outcome.sweep_points.push_back(point);
        if (run.root)
          {
            try
              {
                write_sweep_table(run.directory + "/sweep.csv", sweep.column(), outcome.sweep_points);
              }
            catch (const OutputError &e)
              {
                outcome.files_complete = false;
                outcome.warnings.push_back({"output_incomplete", e.what()});
              }
            std::cout << "    depth " << format_number(find(point.measures, "depth")) << ", force "
                      << format_number(find(point.measures, "total_force")) << ", contact area "
                      << format_number(find(point.measures, "contact_area"));
            if (point.free_rolling)
              std::cout << ", creepage found " << format_number(point.value);
            std::cout << ", " << point.iterations << " iterations" << std::endl;
          }
      }
  }

  void write_sweep_table(const std::string &path, const std::string &swept_column,
                         const std::vector<SweepPoint> &points)
  {
    // The columns every point measured, in the order the first gave them;
    // the swept value first (under its summary key, not repeated).
    std::vector<std::string> keys;
    for (const auto &point : points)
      for (const auto &[key, value] : point.measures)
        if (key != swept_column && std::find(keys.begin(), keys.end(), key) == keys.end())
          keys.push_back(key);
    write_file_atomically(path, [&](std::ostream &out) {
      out << "point," << swept_column << ",free_rolling,iterations";
      for (const auto &key : keys)
        out << ',' << key;
      out << '\n' << std::setprecision(10);
      for (unsigned int p = 0; p < points.size(); ++p)
        {
          const auto &point = points[p];
          out << p + 1 << ',' << point.value + 0. << ',' << int(point.free_rolling) << ','
              << point.iterations;
          for (const auto &key : keys)
            {
              const double v = find(point.measures, key);
              out << ',';
              if (!std::isnan(v))
                out << v + 0.; // + 0. writes -0 as 0
            }
          out << '\n';
        }
    });
  }
} // namespace dualcontact
