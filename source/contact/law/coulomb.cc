#include <dualcontact/contact/law/friction_disc.h>

namespace dualcontact
{
  namespace
  {
    /**
     * Coulomb friction (the paper's Section 4, example 2): the tangential
     * traction lies in the disc |sigma_T| <= f |sigma_N|.
     */
    class Coulomb : public FrictionDisc
    {
    public:
      explicit Coulomb(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Coulomb");
        f = prm.get_double("Friction coefficient");
        prm.leave_subsection();
      }

      static void declare(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Coulomb");
        prm.declare_entry("Friction coefficient", "0.1", dealii::Patterns::Double(0),
                          "[-] f of the friction disc |sigma_T| <= f |sigma_N|, >= 0 "
                          "(the paper's example 2 uses 0.1).");
        prm.leave_subsection();
      }

      FrictionBound friction_bound() const override { return {0., f}; }

    private:
      double f;
    };
  } // namespace

  void register_coulomb(ContactLawRegistry &registry)
  {
    registry.add({"coulomb",
                  "Coulomb friction, |sigma_T| <= f |sigma_N| (Section 4, example 2): "
                  "normal and tangential unknowns solved together, on the primal "
                  "form of either engine",
                  [](dealii::ParameterHandler &prm) { return std::make_unique<Coulomb>(prm); },
                  Coulomb::declare});
  }
} // namespace dualcontact
