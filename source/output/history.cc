#include <dualcontact/output/history.h>

#include <cctype>
#include <iomanip>
#include <vector>
#include <stdexcept>

namespace dualcontact
{
  namespace
  {
    /** The rows of the log at @p path up to iteration @p n (the header excluded). */
    std::vector<std::string> rows_before(const std::string &path, const unsigned int n)
    {
      std::ifstream            in(path);
      std::vector<std::string> rows;
      std::string              line;
      std::getline(in, line); // the header
      while (std::getline(in, line))
        if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0])) &&
            std::stoul(line.substr(0, line.find(','))) <= n)
          rows.push_back(line);
      return rows;
    }
  } // namespace

  HistoryWriter::HistoryWriter(const std::string &path, const unsigned int resume_at)
  {
    const std::vector<std::string> kept =
      resume_at > 0 ? rows_before(path, resume_at) : std::vector<std::string>();
    out.open(path);
    if (!out)
      throw std::runtime_error("cannot write '" + path + "'");
    out << "iteration,load_step,depth,pressure_norm,centre_pressure,max_change,"
           "cells_in_contact\n";
    for (const auto &row : kept)
      out << row << '\n';
    // The resumed run's first record repeats the checkpoint's row: keep the
    // original if it was written. A stop between the checkpoint and its row
    // leaves the row unwritten, and the resumed run then writes it.
    skip_through = kept.empty() ? 0 : std::stoul(kept.back().substr(0, kept.back().find(',')));
    out.flush();
  }

  void HistoryWriter::write(const IterationRecord &r, const unsigned int load_step,
                            const double depth, const double centre_pressure)
  {
    if (broken || (skip_through > 0 && r.iteration <= skip_through))
      return;
    out << r.iteration << ',' << load_step << ',' << std::setprecision(10) << depth
        << ',' << r.pressure_norm << ',' << centre_pressure << ',' << r.max_change
        << ',' << r.points_in_contact << '\n';
    out.flush();
    broken = !out;
  }

} // namespace dualcontact
