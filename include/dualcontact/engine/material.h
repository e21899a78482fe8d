#pragma once

/**
 * @file
 * @brief The Material subsection: linear isotropic elasticity of the body,
 * and of the stamp where it is not rigid (the half-space engine).
 */

#include <dualcontact/base/input_error.h>
#include <dualcontact/engine/halfspace/surface_pair.h>

#include <deal.II/base/parameter_handler.h>

namespace dualcontact
{
  struct MaterialParameters
  {
    double shear_modulus; ///< G, the paper's mu [S] (given, or from Young's modulus)
    double poisson_ratio; ///< nu, in (-1, 0.5]
    double stamp_shear_modulus = 0; ///< 0: a rigid stamp [S]
    double stamp_poisson_ratio = 0.5;
    bool   coupled             = true; ///< the normal-tangential coupling kept

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);

    bool        elastic_stamp() const { return stamp_shear_modulus > 0; }
    SurfacePair surface_pair() const
    {
      return {shear_modulus, poisson_ratio, stamp_shear_modulus, stamp_poisson_ratio, coupled};
    }
    /** @brief Hertz's E*: 1/E* = (1 - nu1)/(2 G1) + (1 - nu2)/(2 G2), the stamp's term 0 if rigid. */
    double contact_modulus() const;
    /** @brief Kalker's combined G: 2/G = 1/G1 + 1/G2 (2 G1 for a rigid stamp). */
    double combined_shear_modulus() const;
    /** @brief Kalker's combined nu: nu/G = (nu1/G1 + nu2/G2)/2 (nu1 for a rigid stamp). */
    double combined_poisson_ratio() const;
    /**
     * @brief Whether the normal and tangential problems couple: unless the
     * coupling is switched off, where (1 - 2 nu1)/G1 differs from
     * (1 - 2 nu2)/G2 (a rigid stamp: where nu1 < 0.5).
     */
    bool couples() const;
  };
} // namespace dualcontact
