#pragma once

/**
 * @file
 * @brief The half-space engine's SurfaceOperator: the influence matrix [B]
 * seen in each cell's contact frame, compliance = F^T B F (F the frames),
 * stiffness by conjugate gradients on it. A field with the normal component
 * alone uses the first column of F; when every c is -e3 only the z block
 * of [B] is built.
 */

#include <dualcontact/contact/constraint.h>
#include <dualcontact/engine/halfspace/influence_operator.h>
#include <dualcontact/engine/surface_operator.h>

#include <array>
#include <memory>

namespace dualcontact
{
  class HalfSpaceOperator : public SurfaceOperator
  {
  public:
    /**
     * @p constraint: c at every cell; @p n_components: how many the contact
     * law needs (1: normal only, 3: with the tangential ones).
     */
    HalfSpaceOperator(const SurfaceGrid &grid, const SurfacePair &pair,
                      const ContactConstraint &constraint, unsigned int n_components, bool use_fft,
                      FftPlanning planning = FftPlanning::estimate, unsigned int fft_threads = 1,
                      bool periodic = false);

    unsigned int n_points() const override { return grid.n_cells(); }
    unsigned int max_components() const override { return n_field_components; }
    void         compliance(const SurfaceField &t, SurfaceField &u) override;
    void         stiffness(const SurfaceField &u, SurfaceField &t) override;
    /**
     * @brief The normal block's circulant inverse (InfluenceOperator::
     * apply_normal_inverse), the normal component read as the z traction,
     * each tangential one as its traction scaled by the normal-to-tangential
     * ratio of a cell's own compliance.
     */
    bool approximate_stiffness(const SurfaceField &u, SurfaceField &t) override;
    /** @brief The compliance itself: one convolution, as cheap as it gets. */
    bool approximate_compliance(const SurfaceField &t, SurfaceField &u) override;
    const Vector<double> &point_areas() const override { return areas; }

    /** @brief The traction directions may change with the stamp position. */
    void set_directions(const std::vector<Tensor<1, 3>> &directions);

    /**
     * @brief Surface displacement components u_x, u_y, u_z (x3 into the body)
     * under the traction @p t; the tangential ones are empty vectors when
     * only the normal block is modelled (they are not computed).
     */
    std::array<Vector<double>, 3> displacement(const SurfaceField &t) const;

    const InfluenceOperator &influence() const { return *matrix; }

    /** @brief Total CG iterations spent in stiffness(). */
    unsigned int cg_iterations = 0;

  private:
    const SurfaceGrid                  grid;
    const unsigned int                 n_field_components;
    std::unique_ptr<InfluenceOperator> matrix;
    /**
     * frame_axis[j * nc + c][k]: the Cartesian component axis(c) of frame
     * vector j at cell k, one contiguous array per pair (streamed, not
     * gathered, on the large grids).
     */
    std::vector<Vector<double>> frame_axis;
    /** +-1 where every frame is the same and only z takes part (frame_axis then empty), else 0. */
    double                      uniform_sign = 0;
    Vector<double>              areas;
    mutable Vector<double>      traction, response;

    double tangential_ratio = 0; ///< of a cell's own compliances, once known

    /** A cell's own normal compliance over its own tangential one. */
    double normal_to_tangential_ratio();

    /** The Cartesian traction blocks of [B]'s components from a frame field. */
    void to_traction(const SurfaceField &t) const;
  };
} // namespace dualcontact
