// Tresca's law alone: three components, and a disc of radius g wherever
// the point is pressed, however lightly: a traction inside stays, one
// outside goes back to the edge along its own direction (at a low pressure
// as at a high one), and a tensile point keeps nothing. On the edge a point
// slips; inside it sticks. The bound over a contact area A is g A, with no
// share of the normal force.

#include <dualcontact/contact/law/contact_law.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

int main()
{
  const auto law = test::tresca(0.5);
  CHECK(law->n_components() == 3);
  const FrictionBound bound = law->friction_bound();
  CHECK(bound.constant == 0.5 && bound.slope == 0);
  CHECK(bound.at(1e-9) == 0.5 && bound.at(100.) == 0.5 && bound.at(0.) == 0);
  CHECK(bound.limit(7., 3.) == 1.5);

  SurfaceField   x(4, 3);
  Vector<double> zero(4); // the primal bound: p <= 0
  x(0, 0) = -1e-3, x(0, 1) = 0.3, x(0, 2) = -0.4; // on the edge at a light pressure
  x(1, 0) = -50, x(1, 1) = 0.3, x(1, 2) = 0.2;    // inside at a high one
  x(2, 0) = -50, x(2, 1) = 3.0, x(2, 2) = -4.0;   // outside: to radius 0.5, not f p
  x(3, 0) = 0.7, x(3, 1) = 0.2, x(3, 2) = 0.1;    // tensile: nothing stays
  law->project(x, zero);
  CHECK(x(0, 0) == -1e-3 && x(0, 1) == 0.3 && x(0, 2) == -0.4);
  CHECK(x(1, 1) == 0.3 && x(1, 2) == 0.2);
  CHECK(std::abs(std::hypot(x(2, 1), x(2, 2)) - 0.5) < 1e-15);
  CHECK(std::abs(x(2, 1) / x(2, 2) + 0.75) < 1e-15);
  CHECK(x(3, 0) == 0 && x(3, 1) == 0 && x(3, 2) == 0);

  SurfaceState state;
  state.traction         = x;
  const ContactSets sets = law->classify(state, SurfaceField(), {true, true, true, false});
  CHECK(sets.slip.is_element(0) && sets.stick.is_element(1) && sets.slip.is_element(2));
  CHECK(sets.separated.is_element(3));
  return test::finish();
}
