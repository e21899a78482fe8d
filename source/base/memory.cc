#include <dualcontact/base/memory.h>

#include <deal.II/base/mpi.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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
      // Line by line: /proc/self/status has text fields ("Name:") among the numbers.
      std::ifstream in(file);
      for (std::string line; std::getline(in, line);)
        if (line.rfind(wanted, 0) == 0)
          return std::strtod(line.c_str() + wanted.size(), nullptr) / 1024.;
      return std::numeric_limits<double>::infinity();
    }

    /** RLIMIT_AS in MB (+inf without a limit). */
    double address_space_limit()
    {
      rlimit limit{};
      if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
        return std::numeric_limits<double>::infinity();
      return double(limit.rlim_cur) / 1048576.;
    }

    /** Room left under RLIMIT_AS in MB (+inf without a limit). */
    double address_space_left()
    {
      const double limit = address_space_limit();
      if (std::isinf(limit))
        return limit;
      const double used = megabytes_field("/proc/self/status", "VmSize:");
      return std::max(0., limit - (std::isinf(used) ? 0. : used));
    }
  } // namespace

  bool memory_nearly_exhausted()
  {
    const double limit = address_space_limit();
    const double total = megabytes_field("/proc/meminfo", "MemTotal:");
    return (!std::isinf(limit) && address_space_left() < 0.1 * limit) ||
           (!std::isinf(total) && megabytes_field("/proc/meminfo", "MemAvailable:") < 0.1 * total);
  }

  double megabytes_available_per_rank(MPI_Comm comm, const double virtual_per_resident)
  {
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const double       own   = std::min(megabytes_field("/proc/meminfo", "MemAvailable:") / ranks,
                                         address_space_left() / virtual_per_resident);
    // MPI's min of +inf is +inf; a large finite number prints better.
    return std::min(dealii::Utilities::MPI::min(own, comm), 1e12);
  }
} // namespace dualcontact
