#pragma once

/**
 * @file
 * @brief summary.json: the run's record, nested by topic (run, mesh,
 * solver, solution, reference, timings; the schema and its units are in
 * summary_schema.h and doc/summary.md), and a list "warnings" (always
 * present, maybe empty) of what a user should know before trusting the
 * numbers, each with a machine-readable code.
 */

#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace dualcontact
{
  class Summary
  {
  public:
    using Value = std::variant<double, long, bool, std::string>;
    void         add(const std::string &key, const Value &value);
    const Value &get(const std::string &key) const;
    double       number(const std::string &key) const { return std::get<double>(get(key)); }
    void         write_json(std::ostream &out) const;
    /** @brief Every key and value, in the order added. */
    const std::vector<std::pair<std::string, Value>> &items() const { return entries; }

    struct Warning
    {
      std::string code; ///< one of summary_warning_codes()
      std::string message;
    };
    /** @brief Add a warning; @p code must be one of summary_warning_codes(). */
    void                        warn(const std::string &code, const std::string &message);
    const std::vector<Warning> &warnings() const { return warning_list; }

  private:
    std::vector<std::pair<std::string, Value>> entries;
    std::vector<Warning>                       warning_list;
  };
} // namespace dualcontact
