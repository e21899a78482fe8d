#include <dualcontact/contact/law/friction_disc.h>

namespace dualcontact
{
  namespace
  {
    /**
     * Tresca friction: a point in contact carries a tangential traction of
     * at most g, whatever its pressure (a lubricated or plastic interface,
     * where the shear strength does not grow with the load).
     */
    class Tresca : public FrictionDisc
    {
    public:
      explicit Tresca(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Tresca");
        g = prm.get_double("Friction bound");
        prm.leave_subsection();
      }

      static void declare(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Tresca");
        prm.declare_entry("Friction bound", "0.01", dealii::Patterns::Double(0),
                          "[stress] g of the friction disc |sigma_T| <= g on the points "
                          "in contact, >= 0; in the scene's stress unit (that of "
                          "Material/Shear modulus).");
        prm.leave_subsection();
      }

      FrictionBound friction_bound() const override { return {g, 0.}; }

    private:
      double g;
    };
  } // namespace

  void register_tresca(ContactLawRegistry &registry)
  {
    registry.add({"tresca",
                  "Tresca friction, |sigma_T| <= g where in contact: a bound that "
                  "does not grow with the pressure",
                  [](dealii::ParameterHandler &prm) { return std::make_unique<Tresca>(prm); },
                  Tresca::declare});
  }
} // namespace dualcontact
