#pragma once

/**
 * @file
 * @brief What a finite body will cost, estimated from its coarse mesh before
 * anything is refined: cells after the global and local refinements, dofs,
 * and the memory of the matrix, its AMG hierarchy and the mesh. Printed when
 * it is large; a body that cannot fit in the memory the machine has free is
 * refused with the estimate, instead of running out of memory mid-setup.
 */

#include <dualcontact/engine/fem/body_shape.h>

#include <mpi.h>

namespace dualcontact
{
  struct BodySizeEstimate
  {
    double cells, dofs, megabytes;
  };

  template <int dim>
  BodySizeEstimate estimate_body_size(const dealii::Triangulation<dim> &coarse,
                                      const FiniteElementParameters     &fe);

  /**
   * @brief Prints the estimate on rank 0 when it is above 256 MB; throws an
   * InputError at Body/Finite element/Global refinements when it is above
   * the memory the machine has free (the same decision on every rank).
   */
  void check_body_size(const BodySizeEstimate &estimate, const MeshContext &context, MPI_Comm comm);
} // namespace dualcontact
