#pragma once

/**
 * @file
 * @brief Surface displacements of an elastic half-space x3 > 0 under surface
 * tractions: the Boussinesq (normal) and Cerruti (tangential) point-load
 * solutions, and their closed-form integrals over a uniformly loaded
 * rectangle (Love 1929). Components are 0 = x, 1 = y, 2 = z (into the body);
 * a traction component pushes in the positive direction of its axis.
 * Formulas: doc/theory.md sections 1-2; each is checked against
 * quadrature of the point kernels in tests/halfspace_kernels.cc.
 */

namespace dualcontact
{
  namespace HalfSpaceKernels
  {
    /**
     * @brief Displacement component @p alpha at the surface point (x, y) due
     * to a unit point force in direction @p beta at the origin.
     */
    double point_load(unsigned int alpha, unsigned int beta, double x, double y,
                      double shear_modulus, double poisson_ratio);

    /**
     * @brief Displacement component @p alpha at (x, y) due to a unit uniform
     * traction in direction @p beta on the rectangle |xi| <= a, |eta| <= b.
     * Finite everywhere, including on the rectangle's edges and corners.
     */
    double rectangle_load(unsigned int alpha, unsigned int beta, double x,
                          double y, double a, double b, double shear_modulus,
                          double poisson_ratio);
  } // namespace HalfSpaceKernels
} // namespace dualcontact
