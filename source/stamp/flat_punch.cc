#include <dualcontact/postprocess/closed_forms.h>
#include <dualcontact/stamp/stamp.h>

namespace dualcontact
{
  namespace
  {
    /** Flat end of radius a; outside it the stamp rises out of reach. */
    class FlatPunch : public Stamp
    {
    public:
      explicit FlatPunch(const double radius) : a(radius) {}
      double height(const Point<2> &p) const override
      {
        return reaches(p) ? 0. : 1e3 * a; // a wall: out of reach
      }
      bool         reaches(const Point<2> &p) const override { return p.norm() <= a; }
      Tensor<1, 2> height_gradient(const Point<2> &) const override { return Tensor<1, 2>(); }
      double       closed_form_force(const double depth, const double contact_modulus) const override
      {
        return ClosedForms::flat_punch_force(a, depth, contact_modulus);
      }

    private:
      const double a;
    };
  } // namespace

  void register_flat_punch(StampRegistry &registry)
  {
    registry.add({"flat punch", "a flat-ended cylinder of radius R",
                  [](const StampParameters &p, ParameterHandler &) { return std::make_unique<FlatPunch>(p.radius); },
                  {}});
  }
} // namespace dualcontact
