#pragma once

/**
 * @file
 * @brief summary.json for a run that stopped before it could write its own:
 * refused for bad input (exit 2), out of memory (exit 7), or ended by a
 * library's exit(). It replaces an earlier run's summary in the directory,
 * so that no stale success remains.
 */

#include <dualcontact/parameters/command_line.h>

#include <string>

namespace dualcontact
{
  /**
   * @brief Where @p command_line's run writes (output_directory(), with the
   * scene's Output/Directory as far as @p prm holds it);
   * "" where no run was asked for (--check, --print-parameters, --resume, no scene).
   */
  std::string directory_of_failed_run(const CommandLine &command_line, ParameterHandler &prm);

  /**
   * @brief Write @p directory/summary.json saying the run ended with @p status
   * and @p message, unless another run holds the directory (its lock) or it
   * cannot be written: this record is the last thing a failing run does, and
   * it fails quietly.
   */
  void write_failure_record(const std::string &directory, const CommandLine &command_line,
                            int status, const std::string &message);

  /**
   * @brief While one lives, a library that ends the process with exit() in
   * the middle of the run (Trilinos' ML does when an allocation fails: "Not
   * enough space to get a matrix row") still leaves summary.json, and the
   * process ends with ExitCode::out_of_memory when memory is nearly
   * exhausted then (memory_nearly_exhausted()), else ExitCode::internal_error.
   * A return or an exception leaves through the destructor, which disarms it.
   */
  class LibraryExitRecord
  {
  public:
    LibraryExitRecord(const std::string &directory, const CommandLine &command_line);
    ~LibraryExitRecord();
    LibraryExitRecord(const LibraryExitRecord &) = delete;
    LibraryExitRecord &operator=(const LibraryExitRecord &) = delete;
  };
} // namespace dualcontact
