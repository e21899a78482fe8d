// Rolling's pieces before anything relies on them: the target and slip of
// loading/rolling.h on a field whose x1 difference is known, the turning
// ball's slip under both readings, the free-rolling search on a model creep
// law, and Kalker's coefficient table.

#include <dualcontact/loading/free_rolling.h>
#include <dualcontact/loading/rolling.h>
#include <dualcontact/postprocess/closed_forms.h>

#include "../check.h"

#include <cmath>

using namespace dualcontact;

namespace
{
  /** A 5 x 5 grid of spacing h with its upstream neighbours, every c = -e3. */
  struct Grid
  {
    const double      h = 0.1;
    RollingPath       path;
    ContactConstraint constraint;
    Grid()
    {
      path.step = h;
      for (unsigned int j = 0; j < 5; ++j)
        for (unsigned int i = 0; i < 5; ++i)
          {
            path.position.emplace_back((i - 2.) * h, (j - 2.) * h);
            path.upstream.push_back(i > 0 ? i - 1 + 5 * j : 5 * j);
          }
      Tensor<1, 3> c;
      c[2] = -1;
      constraint.direction.assign(25, c);
      constraint.gap.reinit(25);
    }
  };
} // namespace

int main()
{
  const Grid   grid;
  const auto   ball = make_stamp(StampParameters{"sphere", 1.});
  // The frame of c = -e3 is (-e3, e1, -e2): component 2 is -u_y.
  const auto frame = contact_frame(grid.constraint.direction[0]);
  CHECK_CLOSE(frame[1][0], 1., 1e-15);
  CHECK_CLOSE(frame[2][1], -1., 1e-15);

  // u_x = 0.01 x1 + 0.002 x2^2, u_y = -0.03 x1: du/dx1 = (0.01, -0.03), which
  // the backward difference takes exactly; with creepages (xi, eta) and spin
  // phi the slip is du/dx1 + (xi - phi x2, eta + phi x1).
  RollingParameters creep;
  creep.mode                  = RollingMode::creepage;
  creep.longitudinal_creepage = 0.004;
  creep.lateral_creepage      = -0.002;
  creep.spin_creepage         = 0.05;
  const RollingKinematics kinematics(creep, grid.path, *ball, 1., 0.1);
  SurfaceState            state;
  state.displacement.reinit(25, 3);
  for (unsigned int k = 0; k < 25; ++k)
    {
      const Point<2> &x        = grid.path.position[k];
      state.displacement(k, 1) = 0.01 * x[0] + 0.002 * x[1] * x[1];
      state.displacement(k, 2) = 0.03 * x[0]; // -u_y
    }
  const SurfaceField slip = kinematics.slip(state, grid.constraint);
  double             worst = 0;
  for (unsigned int k = 0; k < 25; ++k)
    {
      if (k % 5 == 0)
        continue; // the inflow edge has no upstream point
      const Point<2> &x = grid.path.position[k];
      worst = std::max(worst, std::abs(slip(k, 1) - (0.01 + 0.004 - 0.05 * x[1])));
      worst = std::max(worst, std::abs(-slip(k, 2) - (-0.03 - 0.002 + 0.05 * x[0])));
    }
  std::cout << "slip of a linear field: largest error " << worst << std::endl;
  CHECK(worst < 1e-14);

  // The turning ball: per unit rolling distance the body slips past it by
  // f(x)/R along x1 at its surface point, delta/R at the contact plane.
  RollingParameters kinematic;
  kinematic.mode = RollingMode::kinematic;
  SurfaceState rest;
  rest.displacement.reinit(25, 3);
  for (const auto at : {BallVelocityAt::ball_surface, BallVelocityAt::contact_plane})
    {
      kinematic.ball_velocity_at = at;
      const RollingKinematics turning(kinematic, grid.path, *ball, 1., 0.1);
      const SurfaceField      s = turning.slip(rest, grid.constraint);
      for (const unsigned int k : {12u, 13u, 24u})
        {
          const double expected =
            at == BallVelocityAt::contact_plane ? 0.1 : ball->height(grid.path.position[k]);
          CHECK_CLOSE(s(k, 1), expected, 1e-14);
          CHECK_CLOSE(s(k, 2), 0., 1e-14);
        }
    }

  // Free rolling on a model creep law F(xi) = -fP tanh(k (xi - xi*)):
  // found from either side, also from the saturated tail.
  for (const double start : {0., 0.05, -0.08})
    {
      const double xi_star = 0.0123;
      const auto   found   = find_free_rolling_creepage(start, -30., 1e-9, 60, [&](double xi) {
        return std::optional<double>(-0.2 * std::tanh(40 * (xi - xi_star)));
      });
      std::cout << "free rolling from " << start << ": " << found.creepage << " after "
                << found.updates << " updates" << std::endl;
      CHECK(found.converged);
      CHECK_CLOSE(found.creepage, xi_star, 1e-9);
      CHECK(found.updates < 25);
    }
  // A steady state that cannot be reached ends the search, not converged.
  const auto stopped = find_free_rolling_creepage(0., -1., 1e-9, 10, [](double) {
    return std::optional<double>();
  });
  CHECK(!stopped.converged && stopped.updates == 1);

  // Kalker's table at its own nu, and between.
  CHECK_CLOSE(ClosedForms::kalker_circular(0.25).c11, 4.12, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.5).c11, 5.20, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.).c22, 3.40, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.5).c22, 3.98, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.375).c11, 4.66, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.).c23, 1.33, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.5).c23, 1.63, 1e-12);
  CHECK_CLOSE(ClosedForms::kalker_circular(0.125).c23, 1.40, 1e-12);
  return test::finish();
}
