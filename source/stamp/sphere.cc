#include <dualcontact/stamp/stamp.h>

#include <cmath>

namespace dualcontact
{
  namespace
  {
    /** A ball of radius R; beyond r = R its underside is out of reach. */
    class Sphere : public Stamp
    {
    public:
      explicit Sphere(const double radius) : R(radius) {}

      double height(const Point<2> &p) const override
      {
        const double r = p.norm();
        return r < R ? R - std::sqrt(R * R - r * r) : R + (r - R);
      }

      Tensor<1, 2> height_gradient(const Point<2> &p) const override
      {
        const double r = p.norm();
        if (r >= R)
          return (r > 0 ? p / r : Point<2>());
        return p / std::sqrt(R * R - r * r);
      }

      // Exact distance to the sphere centred at (0, 0, depth - R).
      double level_set(const Point<3> &x, const double depth) const override
      {
        return (x - centre(depth)).norm() - R;
      }

      Tensor<1, 3> level_set_gradient(const Point<3> &x, const double depth) const override
      {
        const Tensor<1, 3> d = x - centre(depth);
        return d / d.norm();
      }

      double hertz_radius() const override { return R; }
      bool   hertz_is_approximate() const override { return true; }

    private:
      const double R;
      Point<3>     centre(const double depth) const { return Point<3>(0, 0, depth - R); }
    };
  } // namespace

  void register_sphere(StampRegistry &registry)
  {
    registry.add({"sphere", "a ball of radius R",
                  [](const StampParameters &p) { return std::make_unique<Sphere>(p.radius); },
                  {}});
  }
} // namespace dualcontact
