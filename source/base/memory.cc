#include <dualcontact/base/memory.h>

#include <deal.II/base/mpi.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

namespace dualcontact
{
  namespace
  {
    /** The value of "key: N kB" in @p file, in MB; +inf where it cannot be read. */
    double megabytes_field(const char *file, const std::string &wanted)
    {
      std::ifstream in(file);
      std::string   key, unit;
      double        kilobytes;
      while (in >> key >> kilobytes >> unit)
        if (key == wanted)
          return kilobytes / 1024.;
      return std::numeric_limits<double>::infinity();
    }

    /** Room left under RLIMIT_AS in MB (+inf without a limit). */
    double address_space_left()
    {
      rlimit limit{};
      if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
        return std::numeric_limits<double>::infinity();
      const double used = megabytes_field("/proc/self/status", "VmSize:");
      return std::max(0., double(limit.rlim_cur) / 1048576. - (std::isinf(used) ? 0. : used));
    }
  } // namespace

  double megabytes_available_per_rank(MPI_Comm comm, const double virtual_per_resident)
  {
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const double       own   = std::min(megabytes_field("/proc/meminfo", "MemAvailable:") / ranks,
                                         address_space_left() / virtual_per_resident);
    // MPI's min of +inf is +inf; a large finite number prints better.
    return std::min(dealii::Utilities::MPI::min(own, comm), 1e12);
  }
} // namespace dualcontact
