#include <dualcontact/app/progress.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  ProgressReport::ProgressReport(std::ostream &out, const double interval)
    : out(out)
    , interval(interval)
    , start(Clock::now())
    , last_line(start)
  {}

  double ProgressReport::seconds_since(const Clock::time_point t) const
  {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }

  void ProgressReport::update(const IterationRecord &record)
  {
    if (record.rule_measure <= 0 || seconds_since(last_line) < interval)
      return;
    const double       now = seconds_since(start);
    std::ostringstream line;
    line << std::setprecision(3) << "  iteration " << record.iteration << ": change "
         << record.rule_measure << " (stops below " << record.threshold << "), "
         << record.points_in_contact << " points in contact, " << now << " s";
    // In an outer loop of known length the steps still to come take the
    // most; otherwise the measure falls geometrically in a converging run:
    // extrapolate the rate since the last line to the threshold.
    const double decades = std::log10(last.rule_measure / record.rule_measure);
    if (outer_steps > 1)
      {
        line << ", " << outer_name << " " << outer_step << " of " << outer_steps;
        if (outer_step > outer_first)
          line << ", about "
               << (now - outer_started) / (outer_step - outer_first) * (outer_steps - outer_step + 1)
               << " s left";
      }
    else if (last.rule_measure > 0 && decades > 0 && record.threshold > 0 && now > last_seconds)
      {
        const double to_go = std::log10(record.rule_measure / record.threshold);
        line << ", about " << std::max(0., to_go / decades * (now - last_seconds)) << " s left";
      }
    out << line.str() << std::endl;
    last         = record;
    last_seconds = now;
    last_line    = Clock::now();
  }

  void ProgressReport::set_outer_step(const std::string &name, const unsigned int step,
                                      const unsigned int steps)
  {
    if (name != outer_name || step < outer_step)
      outer_started = seconds_since(start), outer_first = step;
    outer_name  = name;
    outer_step  = step;
    outer_steps = steps;
  }

  void ProgressReport::note(const std::string &text)
  {
    if (seconds_since(last_line) < interval)
      return;
    out << "  " << text << ", " << std::setprecision(3) << seconds_since(start) << " s" << std::endl;
    last_line = Clock::now();
  }
} // namespace dualcontact
