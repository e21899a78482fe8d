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
    /**
     * A new log at @p path; or, with @p resume_at > 0, the rows of the
     * existing one up to that iteration, continued (a resumed run).
     */
    explicit HistoryWriter(const std::string &path, unsigned int resume_at = 0);
    void write(const IterationRecord &record, unsigned int load_step, double depth,
               double centre_pressure);

    /** @brief True once a row could not be written; no row is written after it. */
    bool failed() const { return broken; }

  private:
    std::ofstream out;
    bool          broken       = false;
    unsigned int  skip_through = 0; ///< rows up to this iteration are kept from before
  };
} // namespace dualcontact
