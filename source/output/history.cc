#include <dualcontact/output/history.h>

#include <iomanip>
#include <stdexcept>

namespace dualcontact
{
  HistoryWriter::HistoryWriter(const std::string &path)
    : out(path)
  {
    if (!out)
      throw std::runtime_error("cannot write '" + path + "'");
    out << "iteration,load_step,depth,pressure_norm,centre_pressure,max_change,"
           "cells_in_contact\n";
    out.flush();
  }

  void HistoryWriter::write(const IterationRecord &r, const unsigned int load_step,
                            const double depth, const double centre_pressure)
  {
    if (broken)
      return;
    out << r.iteration << ',' << load_step << ',' << std::setprecision(10) << depth
        << ',' << r.pressure_norm << ',' << centre_pressure << ',' << r.max_change
        << ',' << r.points_in_contact << '\n';
    out.flush();
    broken = !out;
  }

} // namespace dualcontact
