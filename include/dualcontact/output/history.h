#pragma once

/**
 * @file
 * @brief history.csv: a log, a line per iteration, flushed as it goes, so a
 * run that stops early keeps what it did.
 */

#include <dualcontact/iteration/monitor.h>

#include <fstream>
#include <string>

namespace dualcontact
{
  class HistoryWriter
  {
  public:
    explicit HistoryWriter(const std::string &path);
    void write(const IterationRecord &record, unsigned int load_step, double depth,
               double centre_pressure);

  private:
    std::ofstream out;
  };
} // namespace dualcontact
