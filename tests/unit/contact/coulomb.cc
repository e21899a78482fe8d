// The Coulomb law alone: three components; the projection (1.3) + (4.5)
// leaves a traction inside the friction disc unchanged, brings one outside
// back to the disc's edge along its own direction, and leaves nothing where
// the normal traction is tensile; a point in contact on the disc's edge
// slips, one inside sticks unless the next projected step leaves the disc;
// f = 0 allows no tangential traction at all.

#include <dualcontact/contact/law/contact_law.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

int main()
{
  const auto law = test::coulomb(0.5);
  CHECK(law->n_components() == 3);
  CHECK(law->friction_bound().slope == 0.5 && law->friction_bound().constant == 0);

  SurfaceField   x(4, 3);
  Vector<double> bound(4); // the primal bound: p <= 0
  x(0, 0) = -2, x(0, 1) = 0.6, x(0, 2) = -0.8;  // |t| = 1 = f |p|: on the edge
  x(1, 0) = -2, x(1, 1) = 0.3, x(1, 2) = 0.4;   // inside
  x(2, 0) = -1, x(2, 1) = 3.0, x(2, 2) = -4.0;  // outside: to radius 0.5
  x(3, 0) = 0.7, x(3, 1) = 0.2, x(3, 2) = 0.1;  // tensile: nothing stays
  law->project(x, bound);
  CHECK(x(0, 1) == 0.6 && x(0, 2) == -0.8);
  CHECK(x(1, 1) == 0.3 && x(1, 2) == 0.4);
  CHECK(std::abs(std::hypot(x(2, 1), x(2, 2)) - 0.5) < 1e-15);
  CHECK(std::abs(x(2, 1) / x(2, 2) + 0.75) < 1e-15); // along its own direction
  CHECK(x(3, 0) == 0 && x(3, 1) == 0 && x(3, 2) == 0);

  SurfaceState state;
  state.traction         = x;
  const ContactSets sets = law->classify(state, SurfaceField(), {true, true, true, false});
  CHECK(sets.slip.is_element(0) && sets.stick.is_element(1) && sets.slip.is_element(2));
  CHECK(sets.separated.is_element(3) && sets.n_in_contact() == 3);

  // A converged iterate a tolerance inside the edge: it slips if the next
  // step, from t - rho r, leaves the disc (its slip points outwards), and
  // sticks if its slip is zero.
  SurfaceState near;
  near.traction.reinit(2, 3);
  for (unsigned int k = 0; k < 2; ++k)
    near.traction(k, 0) = -2, near.traction(k, 1) = 1 - 1e-7; // f |p| = 1
  SurfaceField trial = near.traction;
  trial(0, 1) += 0.01; // the step adds rho times the slip
  const ContactSets by_trial = law->classify(near, trial, {true, true});
  CHECK(by_trial.slip.is_element(0) && by_trial.stick.is_element(1));
  const ContactSets by_edge = law->classify(near, SurfaceField(), {true, true});
  CHECK(by_edge.stick.is_element(0) && by_edge.stick.is_element(1));

  const auto     frictionless = test::coulomb(0.);
  SurfaceField   y(1, 3);
  Vector<double> zero(1);
  y(0, 0) = -3, y(0, 1) = 1e-3, y(0, 2) = 2.;
  frictionless->project(y, zero);
  CHECK(y(0, 0) == -3 && y(0, 1) == 0 && y(0, 2) == 0);
  return test::finish();
}
