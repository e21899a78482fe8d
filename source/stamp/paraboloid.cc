#include <dualcontact/stamp/stamp.h>

namespace dualcontact
{
  namespace
  {
    /** f = r^2 / (2R): the shape Hertz's theory assumes. */
    class Paraboloid : public Stamp
    {
    public:
      explicit Paraboloid(const double radius) : R(radius) {}
      double       height(const Point<2> &p) const override { return p.norm_square() / (2 * R); }
      Tensor<1, 2> height_gradient(const Point<2> &p) const override { return p / R; }
      double       hertz_radius() const override { return R; }

    private:
      const double R;
    };
  } // namespace

  void register_paraboloid(StampRegistry &registry)
  {
    registry.add({"paraboloid", "its Hertz approximation r^2/(2R)",
                  [](const StampParameters &p, ParameterHandler &) { return std::make_unique<Paraboloid>(p.radius); },
                  {}});
  }
} // namespace dualcontact
