#include <dualcontact/base/startup_text.h>
#include <dualcontact/base/version.h>

#include "version_config.h"

#include <deal.II/base/config.h>

#include <Trilinos_version.h>

namespace dualcontact
{
  const BuildInfo &build_info()
  {
    static const BuildInfo info{DUALCONTACT_VERSION, DUALCONTACT_GIT_REVISION,
                                DEAL_II_PACKAGE_VERSION, TRILINOS_VERSION_STRING};
    return info;
  }

  std::string version_line()
  {
    const BuildInfo &b = build_info();
    return version_line_of(b.version, b.git_revision, b.dealii_version, b.trilinos_version);
  }
} // namespace dualcontact
