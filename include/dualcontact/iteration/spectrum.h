#pragma once

/**
 * @file
 * @brief The step-size limit of Section 3: the first-order scheme is stable
 * for 0 < rho < 2 / lambda_max of the linear part of r (the compliance for
 * the primal form, the stiffness for the dual).
 */

#include <dualcontact/contact/formulation.h>

namespace dualcontact
{
  /**
   * @brief lambda_max of the form's linear part from @p n_steps power
   * iterations (which approach it from below).
   */
  double largest_eigenvalue(Formulation &form, unsigned int n_steps = 30);

  /** @brief 2 / lambda_max, lambda_max enlarged by 2 % for the power iteration's shortfall. */
  double stable_step_limit(Formulation &form, unsigned int n_steps = 30);
} // namespace dualcontact
