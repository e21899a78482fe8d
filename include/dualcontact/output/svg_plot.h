#pragma once

/**
 * @file
 * @brief A line plot as an SVG file: linear axes with round ticks, a polyline
 * with markers per series, a legend. Enough for a sweep's curve, opened by
 * any browser, without a plotting library at run time.
 */

#include <string>
#include <vector>

namespace dualcontact
{
  struct PlotSeries
  {
    std::string         name;
    std::vector<double> x, y;
    bool                dashed = false; ///< a reference curve: dashed, without markers
  };

  struct LinePlot
  {
    std::string             title, x_label, y_label;
    std::vector<PlotSeries> series;
  };

  /** @brief Write @p plot to @p path, whole or not at all (OutputError). */
  void write_svg_plot(const std::string &path, const LinePlot &plot);

  /** @brief Round tick values covering [@p lo, @p hi], about @p wanted of them. */
  std::vector<double> round_ticks(double lo, double hi, unsigned int wanted = 5);
} // namespace dualcontact
