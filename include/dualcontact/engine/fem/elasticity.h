#pragma once

/**
 * @file
 * @brief Linear isotropic elasticity, in one place: the element stiffness
 * matrix and the stress, used by the finite-element body and checked by the
 * manufactured-solution test.
 */

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

namespace dualcontact
{
  /** @brief Lame's first parameter lambda = 2 G nu / (1 - 2 nu). */
  inline double lame_lambda(const double G, const double nu)
  {
    return 2 * G * nu / (1 - 2 * nu);
  }

  /**
   * @brief k_ij = int lambda div phi_i div phi_j + 2 G eps(phi_i) : eps(phi_j)
   * over the cell @p fe_values was reinit'ed on (vector-valued FE from component 0).
   *
   * With @p mean_dilatation the lambda term takes each function's mean
   * divergence over the cell, b_i = (1/|K|) int_K div phi_i: k_ij = lambda
   * |K| b_i b_j + int 2 G eps : eps (Hughes' B-bar / selective reduced
   * integration). As lambda grows only the mean divergence is held to
   * zero, one constraint per cell instead of one per quadrature point, and
   * degree-1 elements no longer lock. Rigid motions and constant strains
   * are kept exactly (tests/unit/engine/fem/mean_dilatation.cc).
   */
  template <int dim>
  void elastic_cell_matrix(const dealii::FEValues<dim> &fe_values, double shear_modulus,
                           double poisson_ratio, bool mean_dilatation, dealii::FullMatrix<double> &k);

  /** @brief sigma = lambda tr(eps) I + 2 G eps, eps the symmetric part of @p grad_u. */
  template <int dim>
  dealii::SymmetricTensor<2, dim> stress(const dealii::Tensor<2, dim> &grad_u,
                                         double shear_modulus, double poisson_ratio);
} // namespace dualcontact
