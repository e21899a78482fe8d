#pragma once

/**
 * @file
 * @brief The command line of the dualcontact executable, and reading a scene
 * (parameter file plus --set overrides) into SceneParameters.
 */

#include <dualcontact/parameters/scene.h>

#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  /** @brief What the user asked for on the command line. */
  struct CommandLine
  {
    std::string scene_file;
    std::string output_directory; ///< --output; empty: from the scene
    std::string resume_directory; ///< --resume DIR: go on from DIR's checkpoint (scene DIR/parameters.prm)
    /** --set "Subsection/Entry=value", in the order given. */
    std::vector<std::pair<std::string, std::string>> overrides;
    std::string print_parameters; ///< "", "prm" or "json"
    bool        check_only = false;
    bool        help       = false;
    bool        version    = false;
    bool        summary_schema = false; ///< --summary-schema
    std::string invocation; ///< the whole command line, as typed (for summary.json)
  };

  /** @brief Parse argv; throws InputError on a malformed command line. */
  CommandLine parse_command_line(int argc, char **argv);

  /** @brief The --help text. */
  std::string usage();

  /**
   * @brief Declare all entries in @p prm, read the scene file, apply the
   * overrides and parse into @p scene. Every mistake becomes an InputError
   * naming the file, line and entry. Returns where each entry got its value,
   * for messages about the scene found later.
   */
  EntryLocator read_scene(const CommandLine &command_line, ParameterHandler &prm,
                          SceneParameters &scene);
} // namespace dualcontact
