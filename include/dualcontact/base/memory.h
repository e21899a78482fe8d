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
} // namespace dualcontact
