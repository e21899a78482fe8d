#include <dualcontact/stamp/stamp.h>

namespace dualcontact
{
  namespace
  {
    /** A rigid flat: the plane x3 = delta. */
    class Plane : public Stamp
    {
    public:
      double       height(const Point<2> &) const override { return 0.; }
      Tensor<1, 2> height_gradient(const Point<2> &) const override { return Tensor<1, 2>(); }
    };
  } // namespace

  void register_plane(StampRegistry &registry)
  {
    registry.add({"plane", "a rigid flat x3 = delta (to press a curved body onto)",
                  [](const StampParameters &, ParameterHandler &) { return std::make_unique<Plane>(); },
                  {}});
  }
} // namespace dualcontact
