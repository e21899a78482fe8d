#pragma once

/**
 * @file
 * @brief Writing results. Every file except the history is written whole or
 * not at all (to a temporary name, then renamed). The history is a log: a
 * line per iteration, flushed, so a run that stops early keeps what it did.
 */

#include <dualcontact/projected_iteration.h>
#include <dualcontact/surface_grid.h>

#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <variant>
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

  /** @brief The flat key-value record of summary.json, keys in insertion order. */
  class Summary
  {
  public:
    using Value = std::variant<double, long, bool, std::string>;
    void add(const std::string &key, const Value &value);
    void write_json(std::ostream &out) const;
    const Value &get(const std::string &key) const;

  private:
    std::vector<std::pair<std::string, Value>> entries;
  };

  /** @brief history.csv: one row per iteration, flushed as it goes. */
  class HistoryWriter
  {
  public:
    explicit HistoryWriter(const std::string &path);
    void write(const IterationRecord &record, unsigned int load_step, double depth,
               double centre_pressure);

  private:
    std::ofstream out;
  };

  /** @brief Named columns of equal length, written as CSV. */
  using Columns = std::vector<std::pair<std::string, std::vector<double>>>;
  void write_csv(const std::string &path, const Columns &columns);

  /** @brief The surface grid's cell fields as a VTU file. */
  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const std::vector<std::pair<std::string, const Vector<double> *>> &fields);
} // namespace dualcontact
