#pragma once

/**
 * @file
 * @brief Meshes of finite bodies, with their boundary parts named by one
 * convention (BoundaryId), distributed over the MPI ranks: p4est for the
 * built-in shapes, METIS partitioning of a shared mesh for imported ones.
 */

#include <dualcontact/parameters.h>

#include <deal.II/distributed/tria_base.h>

#include <memory>

namespace dualcontact
{
  /** @brief The boundary parts every body mesh is given. */
  namespace BoundaryId
  {
    constexpr unsigned int contact    = 0; ///< S_c, the candidate contact surface
    constexpr unsigned int fixed      = 1; ///< S_u, u = 0
    constexpr unsigned int free       = 2; ///< traction-free
    constexpr unsigned int symmetry_x = 3; ///< the plane x1 = 0: u1 = 0
    constexpr unsigned int symmetry_y = 4; ///< the plane x2 = 0: u2 = 0
  } // namespace BoundaryId

  /**
   * @brief The body the scene describes, refined as it asks. @p scene_file
   * resolves a relative mesh path; errors are InputError naming @p locate's
   * place for the entry at fault.
   */
  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  make_body_mesh(const BodyParameters &body, const std::string &scene_file,
                 MPI_Comm communicator, const EntryLocator &locate);
} // namespace dualcontact
