#include <dualcontact/output/files.h>
#include <dualcontact/output/svg_plot.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    // The drawing area inside the picture, in pixels.
    constexpr double width = 640, height = 420, left = 80, right = 20, top = 40, bottom = 60;

    struct Axis
    {
      double lo, hi;
      double to_pixels(const double v, const double from, const double to) const
      {
        return from + (v - lo) / (hi - lo) * (to - from);
      }
    };

    /** The range of the values given (finite ones), widened to its ticks. */
    Axis axis_of(const std::vector<PlotSeries> &series, const bool along_x)
    {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto &s : series)
        for (const double v : along_x ? s.x : s.y)
          if (std::isfinite(v))
            lo = std::min(lo, v), hi = std::max(hi, v);
      if (!std::isfinite(lo))
        lo = 0, hi = 1;
      if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi)))
        lo -= lo == 0 ? 1 : 0.5 * std::abs(lo), hi += hi == 0 ? 1 : 0.5 * std::abs(hi);
      const auto ticks = round_ticks(lo, hi);
      return {std::min(lo, ticks.front()), std::max(hi, ticks.back())};
    }

    std::string label(const double v)
    {
      std::ostringstream s;
      s << std::setprecision(4) << (std::abs(v) < 1e-300 ? 0. : v);
      return s.str();
    }

    std::string escaped(const std::string &text)
    {
      std::string out;
      for (const char c : text)
        out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
      return out;
    }

    const char *colour(const unsigned int i)
    {
      static const char *palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
      return palette[i % 5];
    }

    void draw_axes(std::ostream &o, const LinePlot &plot, const Axis &x, const Axis &y)
    {
      const double x0 = left, x1 = width - right, y0 = height - bottom, y1 = top;
      o << "<rect x='" << x0 << "' y='" << y1 << "' width='" << x1 - x0 << "' height='" << y0 - y1
        << "' fill='none' stroke='black'/>\n";
      for (const double t : round_ticks(x.lo, x.hi))
        {
          const double px = x.to_pixels(t, x0, x1);
          o << "<line x1='" << px << "' y1='" << y0 << "' x2='" << px << "' y2='" << y0 + 5
            << "' stroke='black'/><text x='" << px << "' y='" << y0 + 20
            << "' text-anchor='middle'>" << label(t) << "</text>\n";
        }
      for (const double t : round_ticks(y.lo, y.hi))
        {
          const double py = y.to_pixels(t, y0, y1);
          o << "<line x1='" << x0 - 5 << "' y1='" << py << "' x2='" << x0 << "' y2='" << py
            << "' stroke='black'/><text x='" << x0 - 8 << "' y='" << py + 4
            << "' text-anchor='end'>" << label(t) << "</text>\n";
        }
      o << "<text x='" << (x0 + x1) / 2 << "' y='" << height - 15 << "' text-anchor='middle'>"
        << escaped(plot.x_label) << "</text>\n"
        << "<text transform='translate(18," << (y0 + y1) / 2 << ") rotate(-90)' "
        << "text-anchor='middle'>" << escaped(plot.y_label) << "</text>\n"
        << "<text x='" << (x0 + x1) / 2 << "' y='" << top - 15 << "' text-anchor='middle'>"
        << escaped(plot.title) << "</text>\n";
    }

    void draw_series(std::ostream &o, const PlotSeries &s, const unsigned int i, const Axis &x,
                     const Axis &y)
    {
      const double x0 = left, x1 = width - right, y0 = height - bottom, y1 = top;
      o << "<polyline fill='none' stroke='" << colour(i) << "' stroke-width='2'"
        << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
      for (unsigned int k = 0; k < std::min(s.x.size(), s.y.size()); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
          o << x.to_pixels(s.x[k], x0, x1) << ',' << y.to_pixels(s.y[k], y0, y1) << ' ';
      o << "'/>\n";
      for (unsigned int k = 0; !s.dashed && k < std::min(s.x.size(), s.y.size()); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
          o << "<circle cx='" << x.to_pixels(s.x[k], x0, x1) << "' cy='"
            << y.to_pixels(s.y[k], y0, y1) << "' r='3.5' fill='" << colour(i) << "'/>\n";
      // The legend, top left inside the frame.
      const double ly = top + 18 + 18 * i;
      o << "<line x1='" << left + 12 << "' y1='" << ly - 4 << "' x2='" << left + 40 << "' y2='"
        << ly - 4 << "' stroke='" << colour(i) << "' stroke-width='2'"
        << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/><text x='" << left + 46 << "' y='"
        << ly << "'>" << escaped(s.name) << "</text>\n";
    }
  } // namespace

  std::vector<double> round_ticks(const double lo, const double hi, const unsigned int wanted)
  {
    const double raw  = (hi - lo) / std::max(1u, wanted);
    const double unit = std::pow(10., std::floor(std::log10(raw)));
    double       step = unit;
    for (const double m : {1., 2., 5., 10.})
      if (m * unit >= raw)
        {
          step = m * unit;
          break;
        }
    std::vector<double> ticks;
    for (double t = std::floor(lo / step) * step; t <= hi + 1e-9 * step; t += step)
      ticks.push_back(t);
    if (ticks.back() < hi)
      ticks.push_back(ticks.back() + step);
    return ticks;
  }

  void write_svg_plot(const std::string &path, const LinePlot &plot)
  {
    const Axis x = axis_of(plot.series, true), y = axis_of(plot.series, false);
    write_file_atomically(path, [&](std::ostream &o) {
      o << std::setprecision(6) << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width
        << "' height='" << height << "' font-family='sans-serif' font-size='13'>\n"
        << "<rect width='100%' height='100%' fill='white'/>\n";
      draw_axes(o, plot, x, y);
      for (unsigned int i = 0; i < plot.series.size(); ++i)
        draw_series(o, plot.series[i], i, x, y);
      o << "</svg>\n";
    });
  }
} // namespace dualcontact
