#pragma once

/**
 * @file
 * @brief The body's mesh, distributed over the MPI ranks and refined as the
 * scene asks: p4est for the built-in shapes, METIS partitioning of a shared
 * mesh for imported ones. The shape itself comes from body_shape.h.
 */

#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/engine/fem/size_estimate.h>
#include <dualcontact/parameters/scene.h>

#include <deal.II/distributed/tria_base.h>

#include <memory>
#include <mpi.h>

namespace dualcontact
{
  /** @brief What the body's shape and checks need of @p scene, read from @p scene_file. */
  MeshContext mesh_context(const SceneParameters &scene, const std::string &scene_file,
                           const EntryLocator &locate);

  /**
   * @brief The checks make_body_mesh() makes before it refines anything:
   * the coarse mesh made (an imported one read and checked), the element
   * family against the refinements asked for, the stamp's depth against the
   * body's extent, and the size estimate against the free memory. For
   * --check; throws an InputError.
   */
  template <int dim>
  BodySizeEstimate check_body_mesh(const FiniteElementParameters &fe, const MeshContext &context,
                                   MPI_Comm communicator);

  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  make_body_mesh(const FiniteElementParameters &fe, const MeshContext &context,
                 MPI_Comm communicator);
} // namespace dualcontact
