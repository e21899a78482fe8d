#include <dualcontact/loading/rolling.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>

namespace dualcontact
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void RollingParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Rolling");
    prm.declare_entry("Mode", "none", rolling_mode_choices.pattern(),
                      "none: no rolling. creepage: steady rolling along -x1 with the "
                      "creepages below. kinematic: a ball turning at |omega| = |v|/R about "
                      "x2, its surface velocity taken where 'Ball velocity at' says, plus "
                      "the creepages below. free: the longitudinal creepage is found so that "
                      "the longitudinal force vanishes. Needs a contact law with friction; "
                      "the rolling speed does not enter (doc/rolling.md).");
    prm.declare_entry("Method", "direct", rolling_method_choices.pattern(),
                      "direct: the paper's iteration (4.4), the target of every sticking "
                      "point made from the current iterate's displacement, one solve to "
                      "Solver/Tolerance. march: one cell per step, each step a static "
                      "frictional problem solved to the tolerance, until a step changes "
                      "nothing (the transient rolling whose end is the same steady state).");
    prm.declare_entry("Longitudinal creepage", "0", Double(-1, 1),
                      "[-] xi: rigid slip of the body's surface relative to the stamp along "
                      "x1, per unit rolling distance (for Mode = free, the first guess).");
    prm.declare_entry("Lateral creepage", "0", Double(-1, 1),
                      "[-] eta: the same along x2.");
    prm.declare_entry("Spin creepage", "0", Double(-Double::max_double_value),
                      "[1/L] phi: rigid slip (-phi x2, phi x1) of a spin about x3.");
    prm.declare_entry("Ball velocity at", "ball surface", ball_velocity_choices.pattern(),
                      "Mode = kinematic: where the turning ball's velocity is taken. "
                      "ball surface: at the ball's own surface point above x (slip "
                      "f(x)/R along x1); contact plane: at the point (x1, x2, 0) of the "
                      "undeformed surface (slip delta/R). They differ by v delta/R at the "
                      "centre.");
    prm.declare_entry("Steady tolerance", "1e-6", Double(0, 1),
                      "[-] Method = march: steady when one rolling step changes no "
                      "traction by more than this times the peak pressure.");
    prm.declare_entry("Maximum steps", "2000", Integer(1, 1000000),
                      "[-] Method = march: cap on the rolling steps (one cell each) of one "
                      "steady state.");
    prm.declare_entry("Free rolling tolerance", "1e-4", Double(0, 1),
                      "[-] Mode = free: |F_x| below this times f P ends the search.");
    prm.declare_entry("Maximum creepage updates", "30", Integer(1, 1000),
                      "[-] Mode = free: cap on the secant steps on the creepage.");
    prm.leave_subsection();
  }

  void RollingParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Rolling");
    mode                  = rolling_mode_choices.parse(prm.get("Mode"));
    method                = rolling_method_choices.parse(prm.get("Method"));
    longitudinal_creepage = prm.get_double("Longitudinal creepage");
    lateral_creepage      = prm.get_double("Lateral creepage");
    spin_creepage         = prm.get_double("Spin creepage");
    ball_velocity_at      = ball_velocity_choices.parse(prm.get("Ball velocity at"));
    steady_tolerance      = prm.get_double("Steady tolerance");
    max_steps             = prm.get_integer("Maximum steps");
    free_force_tolerance  = prm.get_double("Free rolling tolerance");
    max_creepage_updates  = prm.get_integer("Maximum creepage updates");
    prm.leave_subsection();
    const bool creeps = longitudinal_creepage != 0 || lateral_creepage != 0 || spin_creepage != 0;
    require(rolls() || !creeps, locate,
            longitudinal_creepage != 0 ? "Loading/Rolling/Longitudinal creepage" :
            lateral_creepage != 0      ? "Loading/Rolling/Lateral creepage" :
                                         "Loading/Rolling/Spin creepage",
            "a creepage needs rolling (Loading/Rolling/Mode = creepage, kinematic or free)");
    require(steady_tolerance > 0, locate, "Loading/Rolling/Steady tolerance", "must be > 0");
    require(mode != RollingMode::free || free_force_tolerance > 0, locate,
            "Loading/Rolling/Free rolling tolerance", "must be > 0 when Mode = free");
  }

  RollingKinematics::RollingKinematics(const RollingParameters &parameters, RollingPath path,
                                       const Stamp &stamp, const double R, const double depth)
    : rolling_path(std::move(path))
    , parameters(parameters)
    , xi(parameters.longitudinal_creepage)
    , ball_slip(rolling_path.position.size())
    , downstream_order(rolling_path.position.size())
  {
    // Upstream lies at x1 - h: increasing x1 visits each point after it.
    std::iota(downstream_order.begin(), downstream_order.end(), 0u);
    std::stable_sort(downstream_order.begin(), downstream_order.end(),
                     [&](const unsigned int a, const unsigned int b) {
                       return rolling_path.position[a][0] < rolling_path.position[b][0];
                     });
    if (parameters.mode != RollingMode::kinematic)
      return;
    // The ball's centre is R above its lowest point, which is at x3 = delta.
    // Per unit rolling distance the body's surface slips past the ball's by
    // e1 - (omega x r)/|v| = (1 - r3/R, 0, r1/R), r from the centre to where
    // the ball's velocity is taken.
    for (unsigned int k = 0; k < ball_slip.size(); ++k)
      {
        const Point<2> &x      = rolling_path.position[k];
        const double    height = stamp.height(x);
        const double    r3     = parameters.ball_velocity_at == BallVelocityAt::contact_plane ?
                                   R - depth :
                                 std::isfinite(height) ? R - height :
                                                         0.; // beyond the ball's reach
        ball_slip[k][0] = 1 - r3 / R;
        ball_slip[k][2] = x[0] / R;
      }
  }

  void RollingKinematics::set_longitudinal_creepage(const double new_xi)
  {
    xi = new_xi;
  }

  Tensor<1, 3> RollingKinematics::rigid_slip(const unsigned int k) const
  {
    const Point<2> &x   = rolling_path.position[k];
    const double    phi = parameters.spin_creepage;
    Tensor<1, 3>    w   = ball_slip[k];
    w[0] += xi - phi * x[1];
    w[1] += parameters.lateral_creepage + phi * x[0];
    return w;
  }

  namespace
  {
    /** The displacement vector at point @p k from its frame components. */
    Tensor<1, 3> displacement_vector(const SurfaceField &u, const RollingKinematics::Frame &frame,
                                     const unsigned int k)
    {
      Tensor<1, 3> v;
      for (unsigned int j = 0; j < 3; ++j)
        v += u(k, j) * frame[j];
      return v;
    }
  } // namespace

  SurfaceField RollingKinematics::target(const SurfaceState &state, const ContactConstraint &c) const
  {
    const SurfaceField      &u      = state.displacement;
    const double             h      = rolling_path.step;
    const std::vector<Frame> &frames = frames_of(c);
    SurfaceField             target(u.n_points(), u.n_components());
    for (unsigned int k = 0; k < u.n_points(); ++k)
      {
        const unsigned int up    = rolling_path.upstream[k];
        const Tensor<1, 3> there = displacement_vector(u, frames[up], up) - h * rigid_slip(k);
        for (unsigned int j = 1; j < 3; ++j)
          target(k, j) = there * frames[k][j];
      }
    return target;
  }

  SurfaceField RollingKinematics::slip(const SurfaceState &state, const ContactConstraint &c) const
  {
    const SurfaceField target_now = target(state, c);
    SurfaceField       s(state.displacement.n_points(), 3);
    for (unsigned int k = 0; k < s.n_points(); ++k)
      for (unsigned int j = 1; j < 3; ++j)
        s(k, j) = (state.displacement(k, j) - target_now(k, j)) / rolling_path.step;
    return s;
  }

  SurfaceField RollingKinematics::undo_difference(const SurfaceField &v, const ContactConstraint &c) const
  {
    SurfaceField u(v);
    if (u.n_components() < 3)
      return u;
    const std::vector<Frame> &frames = frames_of(c);
    for (const unsigned int k : downstream_order)
      {
        const unsigned int up = rolling_path.upstream[k];
        if (up == k)
          continue;
        const Tensor<1, 3> there = displacement_vector(u, frames[up], up);
        for (unsigned int j = 1; j < 3; ++j)
          u(k, j) = v(k, j) + there * frames[k][j];
      }
    return u;
  }

  const std::vector<RollingKinematics::Frame> &
  RollingKinematics::frames_of(const ContactConstraint &c) const
  {
    // The directions change only with the stamp's position (force
    // control): a comparison is cheaper than the frames.
    const std::size_t bytes = c.direction.size() * sizeof(Tensor<1, 3>);
    if (frame_directions.size() != c.direction.size() ||
        std::memcmp(frame_directions.data(), c.direction.data(), bytes) != 0)
      {
        frame_directions = c.direction;
        frames.resize(c.direction.size());
        for (unsigned int k = 0; k < frames.size(); ++k)
          frames[k] = contact_frame(c.direction[k]);
      }
    return frames;
  }
} // namespace dualcontact
