#pragma once

/**
 * @file
 * @brief How much memory a run may still take, for the size checks made
 * before anything large is built (the same decision on every rank).
 */

#include <mpi.h>

namespace dualcontact
{
  /**
   * @brief The resident megabytes each rank of @p comm may still take: the
   * least, over the ranks, of the machine's MemAvailable shared among the
   * ranks and of the room left under the process's address-space limit
   * (ulimit -v) divided by @p virtual_per_resident, the address space a
   * resident megabyte costs (the allocator's and the libraries' reserves
   * are mapped but never touched). Collective.
   */
  double megabytes_available_per_rank(MPI_Comm comm, double virtual_per_resident = 1.5);

  /**
   * @brief Whether this process has all but used up its memory: less than a
   * tenth of its address-space limit left, or of the machine's memory
   * available. Not collective (for a process that is ending).
   */
  bool memory_nearly_exhausted();
} // namespace dualcontact
