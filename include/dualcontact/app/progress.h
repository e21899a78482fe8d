#pragma once

/**
 * @file
 * @brief Long runs talk: a line on the screen every so often while the
 * iteration works, with the stopping rule's measure against its threshold,
 * the contact set, the time spent and an estimate of the time left.
 */

#include <dualcontact/iteration/monitor.h>

#include <chrono>
#include <ostream>
#include <string>

namespace dualcontact
{
  class ProgressReport
  {
  public:
    /** @brief A line at most every @p interval seconds (0: every iteration) to @p out. */
    ProgressReport(std::ostream &out, double interval);

    /** @brief Called with every record; prints when the interval has passed. */
    void update(const IterationRecord &record);

    /** @brief A line of an outer loop (load or rolling steps), on the same clock. */
    void note(const std::string &text);

    /**
     * @brief The run is at step @p step of @p steps of an outer loop of
     * known length (the tangential shift's steps): the time left is then
     * that of the steps still to come, not of the iteration at hand.
     */
    void set_outer_step(const std::string &name, unsigned int step, unsigned int steps);

  private:
    using Clock = std::chrono::steady_clock;
    std::ostream     &out;
    const double      interval;
    Clock::time_point start, last_line;
    /** The record and time of the last line, for the rate of convergence. */
    IterationRecord   last{};
    double            last_seconds = 0;
    /** The outer loop: its name, step, length and the time its first step began. */
    std::string  outer_name;
    unsigned int outer_first = 0, outer_step = 0, outer_steps = 0;
    double       outer_started = 0;

    double seconds_since(Clock::time_point t) const;
  };
} // namespace dualcontact
