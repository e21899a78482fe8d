#pragma once

/**
 * @file
 * @brief The two surfaces that meet on the half-space grid: the body (x3 > 0)
 * and the stamp, rigid or an elastic half-space of its own.
 *
 * Their relative displacement under the traction t on the body (-t on the
 * stamp) is what the contact conditions see. The stamp is the body's mirror
 * image in x3 = 0, so its influences add to the body's where both
 * components are normal or both tangential, and subtract where one is
 * normal and the other tangential (the coupling of the two problems). With
 * the coupling off the two problems are solved apart: Kalker's
 * quasi-identical bodies. doc/theory.md section 10.
 */

namespace dualcontact
{
  struct SurfacePair
  {
    double body_shear_modulus;
    double body_poisson_ratio;
    double stamp_shear_modulus = 0; ///< 0: a rigid stamp
    double stamp_poisson_ratio = 0.5;
    bool   coupled             = true;

    /**
     * @brief The relative displacement component @p alpha at (x, y) under a
     * unit uniform traction in direction @p beta on the rectangle |xi| <= a,
     * |eta| <= b (HalfSpaceKernels::rectangle_load of each body).
     */
    double rectangle_load(unsigned int alpha, unsigned int beta, double x, double y, double a,
                          double b) const;
  };
} // namespace dualcontact
