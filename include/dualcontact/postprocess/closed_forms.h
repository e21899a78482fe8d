#pragma once

/**
 * @file
 * @brief Closed-form answers the solver is checked against (doc/theory.md
 * sections 3 and 4): a rigid paraboloid (Hertz) and a rigid flat circular
 * punch pressed into an elastic half-space. Forces and pressures are positive
 * magnitudes.
 */

namespace dualcontact
{
  namespace ClosedForms
  {
    /** @brief E* = E / (1 - nu^2) = 2 G / (1 - nu) for a rigid stamp. */
    double contact_modulus(double shear_modulus, double poisson_ratio);

    /** @brief Hertz: rigid paraboloid of radius R at approach delta. */
    struct Hertz
    {
      double contact_radius; ///< a = sqrt(R delta)
      double total_force; ///< P = 4/3 E* sqrt(R) delta^{3/2}
      double max_pressure; ///< p0 = 2 E* a / (pi R)
      double depth; ///< delta

      /** @brief p(r) = p0 sqrt(1 - r^2/a^2) inside the contact, 0 outside. */
      double pressure(double r) const;
      /** @brief Surface displacement into the body u_z(r). */
      double displacement(double r, double contact_modulus) const;
    };

    Hertz hertz_from_depth(double radius, double depth, double contact_modulus);
    Hertz hertz_from_force(double radius, double force, double contact_modulus);

    /** @brief Flat punch: F = 2 a E* delta. */
    double flat_punch_force(double radius, double depth, double contact_modulus);

    /**
     * @brief Kalker's creep coefficients C11, C22 and C23 of a circular
     * contact (a/b = 1), from his table at nu = 0, 0.25, 0.5 (C11 3.40, 4.12,
     * 5.20; C22 3.40, 3.67, 3.98; C23 1.33, 1.47, 1.63), linear between the
     * tabled nu. Linear theory, in Kalker's frame (rolling along +x): F_x =
     * -G_c c^2 C11 xi, F_y = -G_c c^2 C22 eta - G_c c^3 C23 phi; G_c = 2 G
     * for a rigid stamp. Our material flows the other way, which turns the
     * spin term's sign (doc/conventions.md). Exact for K = 0 only, which for
     * a rigid stamp means nu = 0.5.
     */
    struct KalkerCoefficients
    {
      double c11, c22, c23;
    };
    KalkerCoefficients kalker_circular(double poisson_ratio);
  } // namespace ClosedForms
} // namespace dualcontact
