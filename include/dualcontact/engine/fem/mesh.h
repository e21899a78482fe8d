#pragma once

/**
 * @file
 * @brief The body's mesh, distributed over the MPI ranks and refined as the
 * scene asks: p4est for the built-in shapes, METIS partitioning of a shared
 * mesh for imported ones. The shape itself comes from body_shape.h.
 */

#include <dualcontact/engine/fem/body_shape.h>

#include <deal.II/distributed/tria_base.h>

#include <memory>
#include <mpi.h>

namespace dualcontact
{
  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  make_body_mesh(const FiniteElementParameters &fe, const MeshContext &context,
                 MPI_Comm communicator);
} // namespace dualcontact
