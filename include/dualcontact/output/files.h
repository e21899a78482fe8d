#pragma once

/**
 * @file
 * @brief Writing result files. Every file except the history is written
 * whole or not at all (to a temporary name, then renamed).
 */

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  /** @brief Write @p path by @p write into a temporary file, then rename. */
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write);

  /**
   * @brief Create @p directory (and parents) and check that a file can be
   * written there; throws InputError naming @p origin ("--output" or the
   * entry's location) otherwise.
   */
  void prepare_output_directory(const std::string &directory, const std::string &origin);

  /** @brief Named columns of equal length, written as CSV. */
  using Columns = std::vector<std::pair<std::string, std::vector<double>>>;
  void write_csv(const std::string &path, const Columns &columns);
} // namespace dualcontact
