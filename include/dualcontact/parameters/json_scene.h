#pragma once

/**
 * @file
 * @brief Scene files in JSON: their entries with the line each is set on,
 * so that a JSON scene's mistakes are reported as "file:line: entry 'A/B':
 * problem", as a prm scene's are.
 *
 * deal.II reads JSON through boost's property tree, which keeps no line
 * numbers and names no entry in its messages; this small reader walks the
 * text itself. An entry is either a plain value, "Shear modulus": "1", or
 * the object --print-parameters json writes, with the value under "value".
 */

#include <string>
#include <vector>

namespace dualcontact
{
  struct JsonEntry
  {
    std::string  path;  ///< "Subsection/Entry"
    std::string  value; ///< as the file spells it (numbers and true/false as text)
    unsigned int line;
  };

  /**
   * @brief Every entry of the JSON scene @p file, in file order. A syntax
   * error is an InputError "file:line: ...".
   */
  std::vector<JsonEntry> read_json_entries(const std::string &file);

  /**
   * @brief The text of the scene file @p file (prm or JSON), without the
   * UTF-8 byte-order mark some editors write before it.
   */
  std::string scene_text(const std::string &file);

  /** @brief Whether @p file is read as JSON (its name ends in .json). */
  bool is_json_scene(const std::string &file);
} // namespace dualcontact
