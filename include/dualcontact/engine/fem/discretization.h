#pragma once

/**
 * @file
 * @brief What every part of the FEM engine shares: the distributed mesh,
 * the vector-valued FE_Q space on it, its geometry mapping and the index
 * sets of this rank. Built once per run.
 */

#include <dualcontact/engine/fem/mesh.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

namespace dualcontact
{
  template <int dim>
  struct FemDiscretization
  {
    FemDiscretization(const FiniteElementParameters &parameters, const MeshContext &context,
                      MPI_Comm communicator, double shear_modulus, double poisson_ratio);

    MPI_Comm                                                  comm;
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>> tria;
    dealii::FESystem<dim>                                     fe;
    dealii::MappingQ<dim>                                     mapping;
    dealii::DoFHandler<dim>                                   dof_handler;
    dealii::IndexSet                                          owned, relevant;
    const double                                              shear_modulus, poisson_ratio;
  };

  /** @brief A dim-dimensional point or vector as 3D: in 2D the second axis is x3. */
  template <int dim, typename T>
  dealii::Point<3> to_3d(const T &x)
  {
    return dim == 3 ? dealii::Point<3>(x[0], x[1], x[2]) : dealii::Point<3>(x[0], 0., x[dim - 1]);
  }

  /** @brief Component @p c (of dim) of a 3D vector, in the same convention. */
  template <int dim>
  double component_3d(const dealii::Tensor<1, 3> &v, const unsigned int c)
  {
    return dim == 3 ? v[c] : v[c == 0 ? 0 : 2];
  }
} // namespace dualcontact
