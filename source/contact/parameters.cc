#include <dualcontact/contact/parameters.h>

namespace dualcontact
{
  void ContactParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Algorithm", "primal", algorithm_choices.pattern(),
                      "primal: iterate on the contact pressure, (1.3) of the "
                      "paper; dual: iterate on the normal displacement, (2.4).");
    prm.declare_entry("Non-penetration condition", "normal gap", condition_choices.pattern(),
                      "The two conditions of (4.1). normal gap: u_N <= delta_N "
                      "along the body normal; linearized: Psi + u . grad Psi >= 0 "
                      "with the whole displacement vector, the pressure acting "
                      "along the stamp normal.");
    const auto &laws = contact_law_registry();
    prm.declare_entry("Law", "frictionless", dealii::Patterns::Selection(laws.selection()),
                      "The contact law on S_c. " + laws.documentation() + ".");
    laws.declare_parameters(prm);
    prm.leave_subsection();
  }

  void ContactParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    algorithm = algorithm_choices.parse(prm.get("Algorithm"));
    condition = condition_choices.parse(prm.get("Non-penetration condition"));
    law_name  = prm.get("Law");
    law       = contact_law_registry().create(law_name, prm);
    prm.leave_subsection();
  }
} // namespace dualcontact
