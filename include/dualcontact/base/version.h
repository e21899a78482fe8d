#pragma once

/**
 * @file
 * @brief What built this program: its version, the git revision it was
 * configured from, and the deal.II and Trilinos it links, for --version,
 * the screen header and summary.json.
 */

#include <string>

namespace dualcontact
{
  struct BuildInfo
  {
    std::string version; ///< dualcontact's, from CMakeLists.txt
    std::string git_revision; ///< at configure time; "unknown" outside git
    std::string dealii_version;
    std::string trilinos_version;
  };

  const BuildInfo &build_info();

  /** @brief One line: "dualcontact 0.5.0 (git ...), deal.II 9.4.1, Trilinos 13.2". */
  std::string version_line();
} // namespace dualcontact
