#include <dualcontact/output/files.h>
#include <dualcontact/output/svg_plot.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  namespace
  {
    std::vector<double> column(const std::vector<SweepPoint> &points, const std::string &key)
    {
      std::vector<double> values;
      for (const auto &point : points)
        {
          double v = std::nan("");
          for (const auto &[k, x] : point.measures)
            if (k == key)
              v = x;
          values.push_back(v);
        }
      return values;
    }

    bool all_finite(const std::vector<double> &v)
    {
      return std::all_of(v.begin(), v.end(), [](const double x) { return std::isfinite(x); });
    }

    /**
     * A force sweep on a period (a rough surface's study): the share of the
     * period in contact over the mean pressure; its depth has no meaning
     * of its own.
     */
    LinePlot contact_area_plot(const SceneParameters &scene, const std::vector<SweepPoint> &points)
    {
      const double period = std::pow(scene.body.half_space.grid_side, 2);
      LinePlot     plot;
      plot.title   = "real contact area and load";
      plot.x_label = "mean pressure F / L^2 [S]";
      plot.y_label = "contact area / L^2 [-]";
      PlotSeries curve{"dualcontact", column(points, "total_force"), column(points, "contact_area")};
      for (double &x : curve.x)
        x /= period;
      for (double &y : curve.y)
        y /= period;
      plot.series.push_back(curve);
      return plot;
    }

    /**
     * The curve a sweep draws: force over depth for a load sweep (with
     * Hertz's where the scene has it; on a period, the contact area over
     * the mean pressure), the creep force ratio over the creepage for a
     * creep curve.
     */
    LinePlot plot_of(const SceneParameters &scene, const std::vector<SweepPoint> &points)
    {
      const SweepParameters &sweep = scene.loading.sweep;
      LinePlot plot;
      const bool periodic = scene.body.engine == Engine::half_space && scene.body.half_space.periodic;
      if (sweep.quantity == SweepQuantity::force && periodic)
        return contact_area_plot(scene, points);
      if (sweep.quantity == SweepQuantity::depth || sweep.quantity == SweepQuantity::force)
        {
          plot.title   = "load and approach";
          plot.x_label = "depth delta [L]";
          plot.y_label = "total normal force [S L^2]";
          plot.series.push_back({"dualcontact", column(points, "depth"), column(points, "total_force")});
          PlotSeries hertz{"Hertz", column(points, "hertz_depth"), column(points, "hertz_total_force"), true};
          if (all_finite(hertz.x) && all_finite(hertz.y))
            plot.series.push_back(hertz);
          return plot;
        }
      const bool        longitudinal = sweep.quantity == SweepQuantity::longitudinal_creepage;
      const std::string creepage     = sweep.column();
      plot.title   = "creep curve";
      plot.x_label = sweep_quantity_choices.name(sweep.quantity) +
                     (sweep.quantity == SweepQuantity::spin_creepage ? " [1/L]" : " [-]");
      const std::string limit_name = scene.contact.law->friction_bound().constant == 0 ? "(f P)" : "(g A)";
      plot.y_label                 = (longitudinal ? "F_x / " : "F_y / ") + limit_name;
      std::vector<double> x;
      for (const auto &point : points)
        x.push_back(point.value);
      plot.series.push_back({"dualcontact", x,
                             column(points, longitudinal ? "creep_force_ratio_x" : "creep_force_ratio_y")});
      // Kalker's linear theory, where it holds: uncoupled, and drawn up to
      // the friction bound (it is the limit of small creepage).
      if (scene.material.couples())
        return plot;
      const auto linear = column(points, longitudinal ? "kalker_linear_force_x" : "kalker_linear_force_y");
      const auto limit  = column(points, "friction_limit");
      PlotSeries kalker{"Kalker linear", {}, {}, true};
      for (unsigned int p = 0; p < points.size(); ++p)
        if (limit[p] > 0 && std::abs(linear[p]) <= limit[p])
          kalker.x.push_back(x[p]), kalker.y.push_back(linear[p] / limit[p]);
      if (kalker.x.size() > 1)
        plot.series.push_back(kalker);
      return plot;
    }

    /** sweep.csv (written as the points came) and sweep.svg, and their keys. */
    class Sweep : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"sweep_quantity", "sweep", "text", "Loading/Sweep/Quantity: the entry stepped through"},
          {"sweep_values", "sweep", "count", "the values Loading/Sweep/Values lists"},
          {"sweep_points_solved", "sweep", "count", "the points solved (all, unless one did not converge); the other sections hold the last"},
          {"sweep_table", "sweep", "text", "the table of the points, a row each: sweep.csv"},
          {"sweep_plot", "sweep", "text", "their curve, force over depth (on a period: contact area over mean pressure) or creep force over creepage: sweep.svg"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const SweepParameters &sweep = context.scene.loading.sweep;
        if (!sweep.active())
          return {};
        const auto &points = context.outcome.sweep_points;
        summary.add("sweep_quantity", sweep_quantity_choices.name(sweep.quantity));
        summary.add("sweep_values", long(sweep.values.size()));
        summary.add("sweep_points_solved", long(points.size()));
        if (points.empty())
          return {"sweep: no point solved"};
        summary.add("sweep_table", std::string("sweep.csv"));
        if (context.root)
          write_svg_plot(context.directory + "/sweep.svg", plot_of(context.scene, points));
        summary.add("sweep_plot", std::string("sweep.svg"));
        return {"sweep: " + std::to_string(points.size()) + " of " + std::to_string(sweep.values.size()) +
                " points solved, in sweep.csv and sweep.svg; summary.json holds the last"};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_sweep()
  {
    return std::make_unique<Sweep>();
  }
} // namespace dualcontact
