#pragma once

/**
 * @file
 * @brief The half-space's compliance on the nodes of a finite body's S_c:
 * the known Green's function made the preconditioner of the FEM dual
 * (doc/theory.md section 7).
 *
 * u_i = sum_j G_ij t_j for nodal pressures t_j on lumped areas A_j:
 * - G_ij = (1 - nu) / (2 pi mu) A_j / |x_i - x_j| (Boussinesq, the load of
 *   node j gathered at its node), summed over j's mirror images in the
 *   model's symmetry planes x1 = 0 and x2 = 0 (the body goes on beyond
 *   them, and so does the pressure);
 * - the node's own load (and images that fall on it: a node on a symmetry
 *   plane) is a uniform pressure on a disc of the same area A, whose centre
 *   sinks (1 - nu) / mu sqrt(A / pi) per unit pressure.
 * A_i G_ij is symmetric, so the map is self-adjoint in the area-weighted
 * product like the body's own. Matrix-free: each rank sums its owned
 * points' rows (O(n^2) kernel values per application, cheap next to an
 * elastic solve), and the rows are gathered, so every rank count gives the
 * same numbers.
 */

#include <dualcontact/engine/fem/parameters.h>

#include <deal.II/base/point.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <functional>
#include <vector>

namespace dualcontact
{
  class HalfSpaceCompliance
  {
  public:
    /**
     * @p gather sums over ranks a vector each rank filled at @p owned (the
     * contact surface's gather()).
     */
    HalfSpaceCompliance(const std::vector<dealii::Point<3>> &points, const dealii::Vector<double> &areas,
                        const std::vector<unsigned int> &owned, Symmetry symmetry,
                        double shear_modulus, double poisson_ratio,
                        std::function<dealii::Vector<double>(const dealii::Vector<double> &)> gather);

    /** @brief u = G t. */
    void apply(const dealii::Vector<double> &t, dealii::Vector<double> &u) const;

    /**
     * @brief The self terms times @p factor. A finite-element surface is
     * softer at the scale of its elements than lumped point loads on a
     * half-space say (a nodal force sinks its node about twice as far as
     * the disc of the node's area does), and the self terms carry that
     * scale: FemSurfaceOperator fits the factor to the body.
     */
    void set_self_factor(const double factor) { self_factor = factor; }

  private:
    std::vector<dealii::Point<3>>  points;
    dealii::Vector<double>         areas;
    std::vector<unsigned int>      owned;
    std::vector<dealii::Point<3>>  mirrors; ///< the sign patterns (+-1, +-1, 1) of the images
    double                         scale; ///< (1 - nu) / (2 pi mu)
    double                         self_factor = 1;
    std::function<dealii::Vector<double>(const dealii::Vector<double> &)> gather;
  };
} // namespace dualcontact
