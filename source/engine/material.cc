#include <dualcontact/engine/material.h>

#include <cmath>
#include <string>

namespace dualcontact
{
  namespace
  {
    void declare_modulus_pair(dealii::ParameterHandler &prm, const std::string &of)
    {
      prm.declare_entry("Young's modulus", "0", dealii::Patterns::Double(0),
                        "[S] Young's modulus E of " + of + ", in place of the shear modulus "
                        "(G = E / (2 (1 + nu))); 0: not given.");
      prm.declare_entry("Poisson ratio", "0.3", dealii::Patterns::Double(-1, 0.5),
                        "[-] Poisson ratio nu of " + of + ", in (-1, 0.5].");
    }

    /** Where locate() names a line or --set, the scene gives the entry; a bare file name: its default. */
    bool given(const EntryLocator &locate, const std::string &entry)
    {
      const std::string where = locate(entry);
      const auto        colon = where.find_last_of(':');
      return where == "--set" ||
             (colon != std::string::npos && colon + 1 < where.size() &&
              where.find_first_not_of("0123456789", colon + 1) == std::string::npos);
    }

    /**
     * G from the subsection's Shear modulus or Young's modulus. Both may be
     * given where they agree (parameters.prm lists both, the shear modulus
     * as found from E, so that a run's record reruns).
     */
    double shear_modulus_of(dealii::ParameterHandler &prm, const EntryLocator &locate,
                            const std::string &path, const double nu)
    {
      const double G = prm.get_double("Shear modulus"), E = prm.get_double("Young's modulus");
      if (E == 0) // not given (parameters.prm lists it so)
        return G;
      const double from_E = E / (2 * (1 + nu));
      require(!given(locate, path + "Shear modulus") || std::abs(G - from_E) <= 1e-9 * from_E, locate,
              path + "Young's modulus",
              "give the shear modulus or Young's modulus, not both (here E / (2 (1 + nu)) = " +
                std::to_string(from_E) + " against a shear modulus of " + std::to_string(G) + ")");
      prm.set("Shear modulus", from_E);
      return from_E;
    }
  } // namespace

  void MaterialParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("Shear modulus", "1", dealii::Patterns::Double(0),
                      "[S] Shear modulus G of the body (the paper's mu); > 0; or give Young's modulus.");
    declare_modulus_pair(prm, "the body");
    prm.declare_entry("Normal-tangential coupling", "full", dealii::Patterns::Selection("full|none"),
                      "Half-space: full keeps the (1 - 2 nu)/G coupling of normal and tangential "
                      "tractions (for an elastic stamp the difference of the two bodies'); none "
                      "solves the two problems apart, as for Kalker's quasi-identical bodies.");
    prm.enter_subsection("Stamp");
    prm.declare_entry("Model", "rigid", dealii::Patterns::Selection("rigid|elastic"),
                      "rigid, or elastic: the stamp is an elastic half-space of its own "
                      "(half-space engine), its compliance added to the body's.");
    prm.declare_entry("Shear modulus", "0", dealii::Patterns::Double(0),
                      "[S] Shear modulus of an elastic stamp; or give Young's modulus.");
    declare_modulus_pair(prm, "an elastic stamp");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void MaterialParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Material");
    poisson_ratio = prm.get_double("Poisson ratio");
    require(poisson_ratio > -1, locate, "Material/Poisson ratio", "must be in (-1, 0.5]");
    shear_modulus = shear_modulus_of(prm, locate, "Material/", poisson_ratio);
    coupled       = prm.get("Normal-tangential coupling") == "full";
    prm.enter_subsection("Stamp");
    if (prm.get("Model") == "elastic")
      {
        stamp_poisson_ratio = prm.get_double("Poisson ratio");
        require(stamp_poisson_ratio > -1, locate, "Material/Stamp/Poisson ratio", "must be in (-1, 0.5]");
        stamp_shear_modulus = shear_modulus_of(prm, locate, "Material/Stamp/", stamp_poisson_ratio);
        require(stamp_shear_modulus > 0, locate, "Material/Stamp/Shear modulus",
                "an elastic stamp needs its shear modulus or Young's modulus, > 0");
      }
    prm.leave_subsection();
    prm.leave_subsection();
    // Open ends of intervals that Patterns::Double cannot express.
    require(shear_modulus > 0, locate, "Material/Shear modulus", "must be > 0");
  }

  double MaterialParameters::contact_modulus() const
  {
    double compliance = (1 - poisson_ratio) / (2 * shear_modulus);
    if (elastic_stamp())
      compliance += (1 - stamp_poisson_ratio) / (2 * stamp_shear_modulus);
    return 1. / compliance;
  }

  double MaterialParameters::combined_shear_modulus() const
  {
    return 2. / (1. / shear_modulus + (elastic_stamp() ? 1. / stamp_shear_modulus : 0.));
  }

  double MaterialParameters::combined_poisson_ratio() const
  {
    const double sum = poisson_ratio / shear_modulus + (elastic_stamp() ? stamp_poisson_ratio / stamp_shear_modulus : 0.);
    return 0.5 * combined_shear_modulus() * sum;
  }

  bool MaterialParameters::couples() const
  {
    const double body  = (1 - 2 * poisson_ratio) / shear_modulus;
    const double stamp = elastic_stamp() ? (1 - 2 * stamp_poisson_ratio) / stamp_shear_modulus : 0.;
    return coupled && std::abs(body - stamp) > 1e-9 * (std::abs(body) + std::abs(stamp) + 1e-300);
  }
} // namespace dualcontact
