#pragma once

/**
 * @file
 * @brief The Material subsection: linear isotropic elasticity of the body.
 */

#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

namespace dualcontact
{
  struct MaterialParameters
  {
    double shear_modulus; ///< G, the paper's mu [S]
    double poisson_ratio; ///< nu, in (-1, 0.5]

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
