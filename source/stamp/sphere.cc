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
        // R - sqrt(R^2 - r^2), written without the cancellation (and the
        // overflow of R^2) that makes a large ball flat or out of reach.
        const double r = p.norm();
        return r < R ? r * r / (R + std::sqrt((R - r) * (R + r))) : R + (r - R);
      }

      Tensor<1, 2> height_gradient(const Point<2> &p) const override
      {
        const double r = p.norm();
        if (r >= R)
          return (r > 0 ? p / r : Point<2>());
        return p / std::sqrt((R - r) * (R + r));
      }

      // Exact distance to the sphere centred at (0, 0, depth - R).
      // |x - c| - R = (|x - c|^2 - R^2) / (|x - c| + R), with z = x3 - depth:
      // |x - c|^2 - R^2 = x1^2 + x2^2 + z^2 + 2 z R, free of cancellation.
      double level_set(const Point<3> &x, const double depth) const override
      {
        const double z = x[2] - depth;
        return (x[0] * x[0] + x[1] * x[1] + z * (z + 2 * R)) / (distance_to_centre(x, depth) + R);
      }

      Tensor<1, 3> level_set_gradient(const Point<3> &x, const double depth) const override
      {
        const Tensor<1, 3> d = x - centre(depth);
        return d / distance_to_centre(x, depth);
      }

      double hertz_radius() const override { return R; }
      bool   hertz_is_approximate() const override { return true; }

    private:
      const double R;
      Point<3>     centre(const double depth) const { return Point<3>(0, 0, depth - R); }
      double       distance_to_centre(const Point<3> &x, const double depth) const
      {
        return std::hypot(x[0], x[1], x[2] - depth + R);
      }
    };
  } // namespace

  void register_sphere(StampRegistry &registry)
  {
    registry.add({"sphere", "a ball of radius R",
                  [](const StampParameters &p, ParameterHandler &) { return std::make_unique<Sphere>(p.radius); },
                  {}});
  }
} // namespace dualcontact
