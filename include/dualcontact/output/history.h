#pragma once

/**
 * @file
 * @brief history.csv: a log, a line per iteration, flushed as it goes, so a
 * run that stops early keeps what it did. A row that cannot be written
 * (disk full) ends the log there, the run goes on and says so.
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

    /** @brief True once a row could not be written; no row is written after it. */
    bool failed() const { return broken; }

  private:
    std::ofstream out;
    bool          broken = false;
  };
} // namespace dualcontact
