#pragma once

/**
 * @file
 * @brief summary.json: a flat key-value record, keys in insertion order,
 * and a list "warnings" (always present, maybe empty) of what a user should
 * know before trusting the numbers.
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

    /** @brief Add @p text to the warnings. */
    void warn(const std::string &text) { warning_list.push_back(text); }
    const std::vector<std::string> &warnings() const { return warning_list; }

  private:
    std::vector<std::pair<std::string, Value>> entries;
    std::vector<std::string>                   warning_list;
  };
} // namespace dualcontact
