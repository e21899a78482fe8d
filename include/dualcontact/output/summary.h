#pragma once

/**
 * @file
 * @brief summary.json: a flat key-value record, keys in insertion order.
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

  private:
    std::vector<std::pair<std::string, Value>> entries;
  };
} // namespace dualcontact
