#pragma once

/**
 * @file
 * @brief The consistent mass matrix of S_c's nodes, replicated and
 * factorized on every rank: the pressure field whose nodal forces are the
 * given ones (M p = f). Needed where a lumped area does not turn a nodal
 * force into a pressure: quadratic triangles, whose vertex forces are near
 * zero under a uniform pressure.
 */

#include <dualcontact/engine/fem/contact_surface.h>

#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

namespace dualcontact
{
  template <int dim>
  class SurfaceMass
  {
  public:
    SurfaceMass(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface);

    /**
     * @brief The nodal values p of the field with M p = @p forces (signed,
     * negative in compression), or, where that field would be tensile
     * somewhere, of the non-tensile field closest to it in L2(S_c).
     */
    dealii::Vector<double> pressure_from_forces(const dealii::Vector<double> &forces) const;

  private:
    dealii::SparsityPattern      pattern;
    dealii::SparseMatrix<double> matrix;
    dealii::SparseDirectUMFPACK  solver;
  };
} // namespace dualcontact
