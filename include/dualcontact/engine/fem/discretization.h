#pragma once

/**
 * @file
 * @brief What every part of the FEM engine shares: the distributed mesh,
 * the vector-valued Lagrange space on it (FE_Q on hexahedra and
 * quadrilaterals, FE_SimplexP on tetrahedra and triangles), its geometry
 * mapping, the matching quadratures, and the index sets of this rank.
 * Built once per run; the mesh decides the element family.
 */

#include <dualcontact/engine/fem/mesh.h>

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>

namespace dualcontact
{
  template <int dim>
  struct FemDiscretization
  {
    FemDiscretization(const FiniteElementParameters &parameters, const MeshContext &context,
                      MPI_Comm communicator, double shear_modulus, double poisson_ratio);

    MPI_Comm                                                  comm;
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>> tria;
    const bool                                                simplex; ///< tetrahedra or triangles
    dealii::FESystem<dim>                                     fe;
    std::unique_ptr<const dealii::Mapping<dim>>               mapping;
    dealii::DoFHandler<dim>                                   dof_handler;
    dealii::IndexSet                                          owned, relevant;
    const double                                              shear_modulus, poisson_ratio;
    const bool mean_dilatation; ///< B-bar: the volumetric term on each cell's mean divergence

    /** @brief One scalar component of the space: FE_Q or FE_SimplexP of the same degree. */
    std::unique_ptr<dealii::FiniteElement<dim>> scalar_element() const;
    /**
     * @brief Whether, on every rank, the owned rows come node by node: each
     * node's dim components are consecutive rows in component order. ML's
     * 'PDE equations' = dim (it aggregates nodes, not single dofs) assumes it.
     */
    bool rows_come_in_nodes() const;
    /** @brief Gauss quadrature with @p n points per direction, for the cells' shape. */
    dealii::Quadrature<dim> cell_quadrature(unsigned int n) const;
    /** @brief The same on the cells' faces. */
    dealii::Quadrature<dim - 1> face_quadrature(unsigned int n) const;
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
