// Plugins by name: every folder's registry lists what the documentation says,
// in that order, makes each plugin, and refuses an unknown name; a Choices
// table parses and names its values both ways.

#include <dualcontact/contact/parameters.h>
#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/iteration/scheme.h>
#include <dualcontact/stamp/stamp.h>

#include "../check.h"

using namespace dualcontact;

int main()
{
  CHECK(stamp_registry().selection() == "sphere|paraboloid|flat punch|plane|expression");
  CHECK(scheme_registry().selection() == "first order|accelerated|conjugate gradient|preconditioned conjugate gradient|anderson|active set|semismooth newton");
  CHECK(contact_law_registry().selection() == "frictionless|coulomb");
  CHECK(body_shape_registry().selection() == "block|cylinder|hemisphere|gmsh");

  const StampParameters paraboloid{"paraboloid", 2., ""};
  CHECK(make_stamp(paraboloid)->hertz_radius() == 2.);
  CHECK(std::abs(make_stamp(paraboloid)->height(Point<2>(2., 0.)) - 1.) < 1e-15);
  CHECK(scheme_registry().create("accelerated")->stable_step_factor() == 0.5);
  bool refused = false;
  try
    {
      scheme_registry().create("third order");
    }
  catch (const std::logic_error &)
    {
      refused = true;
    }
  CHECK(refused);

  for (const Condition c : {Condition::normal_gap, Condition::linearized})
    CHECK(condition_choices.parse(condition_choices.name(c)) == c);
  CHECK(algorithm_choices.name(Algorithm::dual) == "dual");
  CHECK(algorithm_choices.pattern().match("primal") && !algorithm_choices.pattern().match("primary"));
  return test::finish();
}
