#include <dualcontact/engine/material.h>

namespace dualcontact
{
  void MaterialParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("Shear modulus", "1", dealii::Patterns::Double(0),
                      "[S] Shear modulus G of the body (the paper's mu); > 0.");
    prm.declare_entry("Poisson ratio", "0.3", dealii::Patterns::Double(-1, 0.5),
                      "[-] Poisson ratio nu of the body, in (-1, 0.5].");
    prm.leave_subsection();
  }

  void MaterialParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Material");
    shear_modulus = prm.get_double("Shear modulus");
    poisson_ratio = prm.get_double("Poisson ratio");
    prm.leave_subsection();
    // Open ends of intervals that Patterns::Double cannot express.
    require(shear_modulus > 0, locate, "Material/Shear modulus", "must be > 0");
    require(poisson_ratio > -1, locate, "Material/Poisson ratio", "must be in (-1, 0.5]");
  }
} // namespace dualcontact
