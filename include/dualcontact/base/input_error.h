#pragma once

/**
 * @file
 * @brief Errors in what the user gave us: a scene file, a --set override, a
 * command-line option. They are reported as one line naming file, line and
 * entry, and end the run with exit status ExitCode::bad_input.
 */

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dualcontact
{
  /** @brief Exit statuses of the dualcontact executable (see README). */
  namespace ExitCode
  {
    constexpr int converged        = 0;
    constexpr int internal_error   = 1;
    constexpr int bad_input        = 2;
    constexpr int not_converged    = 3;
    constexpr int diverged         = 4;
    constexpr int linear_solver_failed = 5;
    constexpr int output_failed        = 6; ///< converged, but a result file could not be written
    constexpr int out_of_memory        = 7; ///< an allocation failed during the run
  } // namespace ExitCode

  /** @brief A user mistake; what() is the full, human-readable message. */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * @brief Tells where an entry ("Subsection/Entry") got its value, as
   * "file:line", "--set" or "file" (default in force); used in messages.
   */
  using EntryLocator = std::function<std::string(const std::string &)>;

  /** @brief "file:line: entry 'A/B/Entry': problem", the one shape of every input message. */
  inline InputError entry_error(const EntryLocator &locate, const std::string &entry,
                                const std::string &problem)
  {
    return InputError(locate(entry) + ": entry '" + entry + "': " + problem);
  }

  /** @brief Throw entry_error() unless @p ok. */
  inline void require(const bool ok, const EntryLocator &locate, const std::string &entry,
                      const std::string &problem)
  {
    if (!ok)
      throw entry_error(locate, entry, problem);
  }

  /**
   * @brief Where an entry of a parameter file is set, as "file:line", or just
   * "file" when the file does not set it (the default is in force).
   *
   * @p entry_path is "Subsection/Sub-subsection/Entry". deal.II only reports
   * line numbers for errors it finds while parsing; cross-entry checks done
   * afterwards use this to point at the offending line all the same.
   */
  std::string locate_entry(const std::string &file,
                           const std::string &entry_path);

  /** @brief "A/B/Entry" as {"A", "B", "Entry"}. */
  std::vector<std::string> split_entry_path(const std::string &path);

  /** @brief The subsections open just before line @p line of @p file, as "A/B". */
  std::string subsection_path_at(const std::string &file, unsigned int line);

  /**
   * @brief The message of @p error without deal.II's stack trace: for a
   * deal.II exception its print_info() ("Line <N> of file <F>: ..."), else
   * what().
   */
  std::string message_of(const std::exception &error);

  /**
   * @brief Turn the exception deal.II throws from ParameterHandler::parse_input
   * into one line "file:line: entry 'X': problem".
   */
  std::string describe_parse_error(const std::string &file,
                                   const std::exception &error);
} // namespace dualcontact
