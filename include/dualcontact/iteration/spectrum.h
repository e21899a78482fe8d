#pragma once

/**
 * @file
 * @brief The step-size limit of Section 3: the first-order scheme is stable
 * for 0 < rho < 2 / lambda_max of the linear part of r (the compliance for
 * the primal form, the stiffness for the dual).
 */

#include <dualcontact/contact/formulation.h>

#include <functional>

namespace dualcontact
{
  /** @brief Called after each power-iteration step with its number (from 1), for progress lines. */
  using PowerStepObserver = std::function<void(unsigned int step)>;

  /**
   * @brief lambda_max of the form's linear part from @p n_steps power
   * iterations (which approach it from below).
   */
  double largest_eigenvalue(Formulation &form, unsigned int n_steps = 30,
                            const PowerStepObserver &observe = {});

  /** @brief 2 / lambda_max, lambda_max enlarged by 2 % for the power iteration's shortfall. */
  double stable_step_limit(Formulation &form, unsigned int n_steps = 30,
                           const PowerStepObserver &observe = {});

  /** @brief The extreme eigenvalues of a symmetric linear part, as Lanczos found them. */
  struct ExtremeEigenvalues
  {
    double       lambda_min = 0;
    double       lambda_max = 0;
    unsigned int steps      = 0; ///< Lanczos steps taken (fewer than asked if it found an invariant subspace)
    double condition_number() const { return lambda_min > 0 ? lambda_max / lambda_min : 0.; }
  };

  /**
   * @brief lambda_min and lambda_max of the form's linear part restricted to
   * the points with @p moves[k] (all components of the others held at
   * zero), from @p n_steps Lanczos steps with full reorthogonalization, in
   * the inner product weighted by the points' areas @p weights (uniform on
   * the half-space grid; on a FEM surface the linear parts are symmetric in
   * this product only).
   *
   * The Ritz values approach both ends from inside; lambda_max converges
   * within a few tens of steps, lambda_min more slowly (at the rate of
   * sqrt of the condition number), so the condition number found is a lower
   * bound. The linear part must be symmetric (Formulation::symmetric()).
   */
  ExtremeEigenvalues extreme_eigenvalues(Formulation &form, const std::vector<bool> &moves,
                                         const Vector<double> &weights, unsigned int n_steps);
} // namespace dualcontact
