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

  /**
   * @brief elastic_cell_matrix() over a sequence of cells, computed again
   * only when a cell is not a translation of the one before.
   *
   * On a translated cell deal.II's FEValues keeps the mapping's data (the
   * Jacobians, JxW and the transformed gradients) from the cell before, so
   * the matrix would come out the same to the last bit; reusing it skips
   * the quadrature loop. On a globally refined block that is nearly every
   * cell (tests/unit/engine/fem/cell_stiffness.cc). A mapping of degree
   * above one never reports a translation, nor does deal.II on more than
   * one thread (it stops looking, so that results do not depend on the
   * order threads meet the cells); then every cell is computed. dualcontact
   * runs one thread per rank.
   */
  template <int dim>
  class CellStiffness
  {
  public:
    CellStiffness(const dealii::Mapping<dim> &mapping, const dealii::FiniteElement<dim> &fe,
                  const dealii::Quadrature<dim> &quadrature, double shear_modulus,
                  double poisson_ratio, bool mean_dilatation);

    /** The stiffness of @p cell; valid until the next call. */
    const dealii::FullMatrix<double> &
    of(const typename dealii::Triangulation<dim>::cell_iterator &cell);

    /** How many cells were computed rather than reused, since construction. */
    unsigned int n_computed() const { return computed; }

  private:
    dealii::FEValues<dim>      fe_values;
    const double               shear_modulus, poisson_ratio;
    const bool                 mean_dilatation;
    dealii::FullMatrix<double> k;
    bool                       has_matrix = false;
    unsigned int               computed   = 0;
  };

  /** @brief sigma = lambda tr(eps) I + 2 G eps, eps the symmetric part of @p grad_u. */
  template <int dim>
  dealii::SymmetricTensor<2, dim> stress(const dealii::Tensor<2, dim> &grad_u,
                                         double shear_modulus, double poisson_ratio);
} // namespace dualcontact
