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
   */
  template <int dim>
  void elastic_cell_matrix(const dealii::FEValues<dim> &fe_values, double shear_modulus,
                           double poisson_ratio, dealii::FullMatrix<double> &k);

  /** @brief sigma = lambda tr(eps) I + 2 G eps, eps the symmetric part of @p grad_u. */
  template <int dim>
  dealii::SymmetricTensor<2, dim> stress(const dealii::Tensor<2, dim> &grad_u,
                                         double shear_modulus, double poisson_ratio);
} // namespace dualcontact
