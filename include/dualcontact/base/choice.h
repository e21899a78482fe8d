#pragma once

/**
 * @file
 * @brief A fixed choice of the parameter file as an enum: one table gives the
 * Selection pattern, the parse (once, when the scene is read) and the name
 * written back to summary.json. Nothing compares strings after parsing.
 */

#include <deal.II/base/patterns.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  template <typename Enum>
  class Choices
  {
  public:
    Choices(std::vector<std::pair<std::string, Enum>> table)
      : table(std::move(table))
    {}

    dealii::Patterns::Selection pattern() const
    {
      std::string s;
      for (const auto &[name, value] : table)
        s += (s.empty() ? "" : "|") + name;
      return dealii::Patterns::Selection(s);
    }

    /** @brief The value named @p name; the pattern has already checked it. */
    Enum parse(const std::string &name) const
    {
      for (const auto &[n, value] : table)
        if (n == name)
          return value;
      throw std::logic_error("'" + name + "' is not one of " + pattern().description());
    }

    const std::string &name(const Enum value) const
    {
      for (const auto &[n, v] : table)
        if (v == value)
          return n;
      throw std::logic_error("a value without a name");
    }

  private:
    std::vector<std::pair<std::string, Enum>> table;
  };
} // namespace dualcontact
