#pragma once

/**
 * @file
 * @brief A look at a gmsh .msh text before deal.II reads it. deal.II's reader
 * trusts the counts a file declares (it reserves memory for them) and reports
 * a bad number as a missing section; this check names the real problem.
 */

#include <string>

namespace dualcontact
{
  /**
   * @brief What is wrong with the .msh text @p text, in words fit for a
   * message ("" when nothing is): a format version other than 2.x or 4.x, a
   * binary file, a node or element count larger than the file could hold,
   * a node coordinate that is not a finite number (with its line).
   */
  std::string msh_text_problem(const std::string &text);
} // namespace dualcontact
