// Plugins by name: every folder's registry lists what the documentation says,
// in that order, makes each plugin, and refuses an unknown name; a scheme's
// traits are asked of the registry without making it; a Choices
// table parses and names its values both ways.

#include <dualcontact/contact/parameters.h>
#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/iteration/scheme.h>
#include <dualcontact/stamp/stamp.h>

#include "../check.h"

using namespace dualcontact;

int main()
{
  CHECK(stamp_registry().selection() == "sphere|paraboloid|flat punch|plane|expression|height map|random surface");
  CHECK(scheme_registry().selection() == "first order|accelerated|conjugate gradient|preconditioned conjugate gradient|anderson|active set|semismooth newton");
  CHECK(contact_law_registry().selection() == "frictionless|coulomb|tresca");
  CHECK(body_shape_registry().selection() == "block|cylinder|hemisphere|gmsh");

  const StampParameters paraboloid{"paraboloid", 2.};
  CHECK(make_stamp(paraboloid)->hertz_radius() == 2.);
  CHECK(std::abs(make_stamp(paraboloid)->height(Point<2>(2., 0.)) - 1.) < 1e-15);
  CHECK(scheme_registry().create("accelerated")->traits.stable_step_factor == 0.5);
  // A scheme's traits are registered with it: asked of the registry without
  // making one, and the same as the made scheme's.
  CHECK(scheme_registry().traits("accelerated").stable_step_factor == 0.5);
  CHECK(scheme_registry().traits("first order").monotone);
  CHECK(!scheme_registry().traits("active set").handles_friction);
  CHECK(scheme_registry().traits("preconditioned conjugate gradient").needs_preconditioner);
  CHECK(!scheme_registry().traits("conjugate gradient").needs_preconditioner);
  CHECK(!scheme_registry().traits("semismooth newton").handles_dual);
  for (const std::string name : {"first order", "anderson", "active set", "semismooth newton"})
    {
      const auto          scheme     = scheme_registry().create(name);
      const SchemeTraits &registered = scheme_registry().traits(name), &made = scheme->traits;
      CHECK(registered.uses_step == made.uses_step && registered.handles_unsymmetric == made.handles_unsymmetric &&
            registered.starts_from_contact_set == made.starts_from_contact_set);
    }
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
