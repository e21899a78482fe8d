#pragma once

/**
 * @file
 * @brief What --help and --version print, header-only and without deal.II:
 * the `dualcontact` launcher answers those two itself (app/launcher.cc),
 * without starting the solver and its libraries, and the solver prints the
 * same text.
 */

#include <string>

namespace dualcontact
{
  /** @brief The --help text. */
  inline const char *usage_text()
  {
    return "Usage: dualcontact [options] SCENE.prm\n"
           "\n"
           "Solve the contact problem the scene file describes.\n"
           "\n"
           "Options:\n"
           "  --output DIR                 write results into DIR (default: the\n"
           "                               scene's Output/Directory, else\n"
           "                               output/<scene name>)\n"
           "  --set \"Subsection/Entry=value\"\n"
           "                               override an entry of the scene file;\n"
           "                               repeatable, applied in order\n"
           "  --print-parameters [prm|json]\n"
           "                               print every entry with its default,\n"
           "                               unit, allowed values and description\n"
           "  --resume DIR                 go on with the interrupted run in DIR from\n"
           "                               its checkpoint.txt (the scene is\n"
           "                               DIR/parameters.prm; --set still applies)\n"
           "  --check                      validate the scene and exit\n"
           "  --summary-schema             print summary.json's keys, sections\n"
           "                               and units (doc/summary.md)\n"
           "  --version                    the version, git revision, deal.II and\n"
           "                               Trilinos versions\n"
           "  --help                       this text\n"
           "\n"
           "Exit status: 0 converged, 2 bad input, 3 not converged within the\n"
           "iteration cap, 4 diverged, 5 a linear solve failed, 6 converged but a\n"
           "result file could not be written, 7 out of memory, 1 internal error;\n"
           "128 + N when signal N ended it (130 SIGINT, 143 SIGTERM, 137 SIGKILL).\n";
  }

  /** @brief "dualcontact 0.5.0 (git ...), deal.II 9.4.1, Trilinos 13.2". */
  inline std::string version_line_of(const std::string &version, const std::string &git_revision,
                                     const std::string &dealii_version, const std::string &trilinos_version)
  {
    return "dualcontact " + version + " (git " + git_revision + "), deal.II " + dealii_version +
           ", Trilinos " + trilinos_version;
  }
} // namespace dualcontact
