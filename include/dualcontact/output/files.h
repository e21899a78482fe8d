#pragma once

/**
 * @file
 * @brief Writing result files. Every file except the history is written
 * whole or not at all (to a temporary name, then renamed).
 */

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  /** @brief A result file that could not be written (disk full, ...). */
  struct OutputError : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /**
   * @brief Write @p path by @p write into a temporary file, then rename. On
   * failure (also an exception from @p write) the temporary is removed and
   * OutputError thrown: the file is then absent, or as it was before.
   */
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write);

  /**
   * @brief SIGTERM, SIGINT and SIGHUP remove the temporary file being
   * written, then end the process as the signal would have.
   */
  void remove_temporaries_on_signals();

  /**
   * @brief Create @p directory (and parents) and check that a file can be
   * written there; throws InputError naming @p origin ("--output" or the
   * entry's location) otherwise.
   */
  void prepare_output_directory(const std::string &directory, const std::string &origin);

  /**
   * @brief Make this process the one run writing into @p directory: an
   * advisory lock on its lock_file_name(), held until the process ends
   * (however it ends), with the process id in the file. Throws InputError
   * naming the holder when another process holds it.
   */
  void lock_output_directory(const std::string &directory);

  /** @brief ".dualcontact.lock": the lock file of an output directory. */
  const char *lock_file_name();

  /**
   * @brief Removes from @p directory the files an earlier run of dualcontact
   * wrote there (by their names: history.csv, profile_iteration_0020.csv,
   * volume_00.3.vtu, ...), so that none of them passes for this run's; any
   * other file is left alone. Returns how many were removed.
   */
  unsigned int remove_earlier_results(const std::string &directory);

  /** @brief "profile_iteration_0005": the name of a file of iteration @p n, without extension. */
  std::string iteration_stem(const std::string &prefix, unsigned int n);

  /** @brief "iteration_0005": what names the field files of iteration @p n. */
  std::string field_label_of_iteration(unsigned int n);

  /** @brief "point_0003": what names the field files of a sweep's point @p n (from 1). */
  std::string field_label_of_sweep_point(unsigned int n);

  /**
   * @brief fields.pvd, the record ParaView opens to step through the field
   * files written: pairs of (iteration, file name within the directory).
   */
  void write_pvd_record(const std::string &path,
                        const std::vector<std::pair<double, std::string>> &files);

  /** @brief Named columns of equal length, written as CSV. */
  using Columns = std::vector<std::pair<std::string, std::vector<double>>>;
  void write_csv(const std::string &path, const Columns &columns);
} // namespace dualcontact
