#pragma once

/**
 * @file
 * @brief Steady rolling (the paper's Section 4, example 2): the stamp rolls
 * over the body along -x1, so in the stamp's frame the body's material flows
 * along +x1. The slip of the body's surface relative to the stamp, per unit
 * rolling distance (the relative velocity v_T' / |v_c|), is
 *
 *     s = du_T/dx1 + w(x),                                         (4.3)
 *
 * w the rigid slip: creepages (xi - phi x2, eta + phi x1), plus, for a ball
 * turning at |omega| = |v|/R, the slip of its surface (doc/rolling.md).
 * The derivative is the backward difference over one cell h, so a steady
 * state solves, at every sticking point, u_T(x) = u_T(x - h e1) - h w(x):
 * the target of a static frictional problem. Rolling is marched one cell
 * per step, each step a static problem, until nothing changes: the march's
 * fixed point is the paper's iteration (4.4)-(4.5) with differences.
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/contact/constraint.h>
#include <dualcontact/contact/surface_state.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <vector>

namespace dualcontact
{
  enum class RollingMode
  {
    none,
    creepage,
    kinematic,
    free
  };
  inline const Choices<RollingMode> rolling_mode_choices{{{"none", RollingMode::none},
                                                          {"creepage", RollingMode::creepage},
                                                          {"kinematic", RollingMode::kinematic},
                                                          {"free", RollingMode::free}}};

  /** @brief Where the turning ball's surface velocity is taken (kinematic rolling). */
  enum class BallVelocityAt
  {
    ball_surface,
    contact_plane
  };
  inline const Choices<BallVelocityAt> ball_velocity_choices{
    {{"ball surface", BallVelocityAt::ball_surface},
     {"contact plane", BallVelocityAt::contact_plane}}};

  /** @brief How the steady state is found. */
  enum class RollingMethod
  {
    direct,
    march
  };
  inline const Choices<RollingMethod> rolling_method_choices{
    {{"direct", RollingMethod::direct}, {"march", RollingMethod::march}}};

  struct RollingParameters
  {
    RollingMethod  method = RollingMethod::direct;
    RollingMode    mode = RollingMode::none;
    double         longitudinal_creepage = 0; ///< xi [-]
    double         lateral_creepage      = 0; ///< eta [-]
    double         spin_creepage         = 0; ///< phi [1/L]
    BallVelocityAt ball_velocity_at      = BallVelocityAt::ball_surface;
    double         steady_tolerance      = 1e-6; ///< relative traction change per step
    unsigned int   max_steps             = 2000; ///< rolling steps (cells) before giving up
    double         free_force_tolerance  = 1e-4; ///< |F_x| / (f P) for free rolling
    unsigned int   max_creepage_updates  = 30; ///< secant steps on xi for free rolling

    bool rolls() const { return mode != RollingMode::none; }

    /** @brief Subsection Loading/Rolling. */
    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };

  /** @brief The contact points as rolling sees them (the engine provides it). */
  struct RollingPath
  {
    double                    step = 0; ///< h, the rolling distance of one step [L]
    std::vector<Point<2>>     position; ///< (x1, x2) of each point
    std::vector<unsigned int> upstream; ///< the point at x - h e1 (itself at the inflow edge)
  };

  /** @brief The rigid slip w and the targets and slips it gives. */
  class RollingKinematics
  {
  public:
    /** For the ball at approach @p depth; @p ball_radius is the stamp's R. */
    RollingKinematics(const RollingParameters &parameters, RollingPath path, const Stamp &stamp,
                      double ball_radius, double depth);

    /** @brief Replace the longitudinal creepage xi (free rolling searches it). */
    void set_longitudinal_creepage(double xi);
    double longitudinal_creepage() const { return xi; }

    /**
     * @brief Components 1, 2 of the target one step downstream of @p state:
     * t_j . (u(x - h e1) - h w(x)), u the displacement vector from the frame
     * components of @p state at the upstream point.
     */
    SurfaceField target(const SurfaceState &state, const ContactConstraint &constraint) const;

    /**
     * @brief The slip per unit rolling distance of a steady @p state (the
     * paper's v_T' / |v_c|), components 1, 2 in the contact frame.
     */
    SurfaceField slip(const SurfaceState &state, const ContactConstraint &constraint) const;

    /**
     * @brief The inverse of the target's linear part taken from the
     * displacement, v -> v - (target(v) - target(0)) on components 1, 2:
     * u with u - L u = @p v, summed along each line from the inflow edge
     * (where the upstream point is the point itself, u = v). A Newton
     * scheme's preconditioner undoes the rolling difference with it.
     */
    SurfaceField undo_difference(const SurfaceField &v, const ContactConstraint &constraint) const;

    using Frame = std::array<Tensor<1, 3>, 3>;

  private:
    RollingPath               rolling_path;
    RollingParameters         parameters;
    double                    xi;
    std::vector<Tensor<1, 3>> ball_slip; ///< the turning ball's part of w, per point
    std::vector<unsigned int> downstream_order; ///< each point after its upstream one
    mutable std::vector<Tensor<1, 3>> frame_directions; ///< the c the frames are of
    mutable std::vector<Frame>        frames;
    /** Each point's contact frame for the directions of @p c (kept while they hold). */
    const std::vector<Frame> &frames_of(const ContactConstraint &c) const;
    Tensor<1, 3>              rigid_slip(unsigned int k) const;
  };

} // namespace dualcontact
