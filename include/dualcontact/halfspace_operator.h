#pragma once

/**
 * @file
 * @brief The half-space engine's SurfaceOperator: the influence matrix [B]
 * restricted to the contact condition's directions, compliance = C^T B C,
 * stiffness by conjugate gradients on it.
 */

#include <dualcontact/contact_condition.h>
#include <dualcontact/influence_operator.h>
#include <dualcontact/surface_operator.h>

#include <memory>

namespace dualcontact
{
  /** @brief The elastic half-space seen from the grid cells. */
  class HalfSpaceOperator : public SurfaceOperator
  {
  public:
    /**
     * @p directions: c at every cell (contact_condition.h); if @p normal_only,
     * only the z block of [B] is built.
     */
    HalfSpaceOperator(const SurfaceGrid &grid, double shear_modulus,
                      double poisson_ratio, const ContactConstraint &constraint,
                      bool use_fft);

    unsigned int n_points() const override { return grid.n_cells(); }
    void compliance(const Vector<double> &p, Vector<double> &w) override;
    void stiffness(const Vector<double> &w, Vector<double> &p) override;
    const Vector<double> &point_areas() const override { return areas; }

    /** @brief The traction directions may change with the stamp position. */
    void set_directions(const std::vector<Tensor<1, 3>> &directions);

    /**
     * @brief Surface displacement components u_x, u_y, u_z (x3 into the body)
     * under the pressure @p p; tangential ones are zero when only the normal
     * block is modelled.
     */
    std::array<Vector<double>, 3> displacement(const Vector<double> &p) const;

    const InfluenceOperator &influence() const { return *matrix; }

    /** @brief Total CG iterations spent in stiffness(). */
    unsigned int cg_iterations = 0;

  private:
    const SurfaceGrid                  grid;
    std::unique_ptr<InfluenceOperator> matrix;
    std::vector<Tensor<1, 3>>          directions;
    Vector<double>                     areas;
    mutable Vector<double>             traction, response;

    void to_traction(const Vector<double> &p) const;
  };
} // namespace dualcontact
