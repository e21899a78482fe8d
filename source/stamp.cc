#include <dualcontact/stamp.h>

#include <deal.II/base/function_parser.h>

#include <cmath>

namespace dualcontact
{
  double Stamp::level_set(const Point<3> &x, const double depth) const
  {
    return x[2] - depth + height(Point<2>(x[0], x[1]));
  }

  Tensor<1, 3> Stamp::level_set_gradient(const Point<3> &x, double) const
  {
    const Tensor<1, 2> g = height_gradient(Point<2>(x[0], x[1]));
    Tensor<1, 3>       n;
    n[0] = g[0];
    n[1] = g[1];
    n[2] = 1.;
    return n;
  }

  double Stamp::distance_along(const Point<3> &x, const Tensor<1, 3> &n,
                               const double depth) const
  {
    // Newton on psi(t) = Psi_vertical(x + t n), Psi_vertical = x3 - delta + f:
    // its zero is where the ray meets the stamp surface x3 = delta - f.
    auto psi = [&](const double t) {
      const Point<3> y = x + t * n;
      return y[2] - depth + height(Point<2>(y[0], y[1]));
    };
    auto dpsi = [&](const double t) {
      const Point<3>     y = x + t * n;
      const Tensor<1, 2> g = height_gradient(Point<2>(y[0], y[1]));
      return n[2] + g[0] * n[0] + g[1] * n[1];
    };
    if (n[2] >= 0 && dpsi(0) >= 0)
      return out_of_reach; // facing away from the stamp
    double t = 0;
    for (unsigned int it = 0; it < 50; ++it)
      {
        const double slope = dpsi(t);
        if (!(std::abs(slope) > 1e-12))
          return out_of_reach;
        const double step = psi(t) / slope;
        t -= step;
        if (std::abs(step) <= 1e-14 * (1 + std::abs(t)))
          return std::abs(psi(t)) < 1e-9 * (1 + std::abs(t)) ? t : out_of_reach;
      }
    return out_of_reach;
  }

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

    private:
      const double R;
      Point<3>     centre(const double depth) const { return Point<3>(0, 0, depth - R); }
    };

    class Paraboloid : public Stamp
    {
    public:
      explicit Paraboloid(const double radius) : R(radius) {}
      double height(const Point<2> &p) const override
      {
        return p.norm_square() / (2 * R);
      }
      Tensor<1, 2> height_gradient(const Point<2> &p) const override
      {
        return p / R;
      }
      double hertz_radius() const override { return R; }

    private:
      const double R;
    };

    /** Flat end of radius a; outside it the stamp rises out of reach. */
    class FlatPunch : public Stamp
    {
    public:
      explicit FlatPunch(const double radius) : a(radius) {}
      double height(const Point<2> &p) const override
      {
        return p.norm() <= a ? 0. : 1e3 * a; // a wall: out of reach
      }
      Tensor<1, 2> height_gradient(const Point<2> &) const override
      {
        return Tensor<1, 2>();
      }

    private:
      const double a;
    };

    /** A rigid flat: the plane x3 = delta. */
    class Plane : public Stamp
    {
    public:
      double       height(const Point<2> &) const override { return 0.; }
      Tensor<1, 2> height_gradient(const Point<2> &) const override { return Tensor<1, 2>(); }
    };

    class ExpressionStamp : public Stamp
    {
    public:
      ExpressionStamp(const std::string &expression, const double radius)
        : f(1)
        , scale(radius)
      {
        f.initialize("x,y", expression, {{"R", radius}});
      }
      double height(const Point<2> &p) const override { return f.value(p); }
      Tensor<1, 2> height_gradient(const Point<2> &p) const override
      {
        // Central differences, step relative to the stamp's length scale.
        const double step = 1e-6 * scale;
        Tensor<1, 2> g;
        for (unsigned int d = 0; d < 2; ++d)
          {
            Point<2> plus = p, minus = p;
            plus[d] += step;
            minus[d] -= step;
            g[d] = (f.value(plus) - f.value(minus)) / (2 * step);
          }
        return g;
      }

    private:
      dealii::FunctionParser<2> f;
      const double              scale;
    };
  } // namespace

  std::unique_ptr<Stamp> make_stamp(const StampParameters &parameters)
  {
    if (parameters.shape == "sphere")
      return std::make_unique<Sphere>(parameters.radius);
    if (parameters.shape == "paraboloid")
      return std::make_unique<Paraboloid>(parameters.radius);
    if (parameters.shape == "plane")
      return std::make_unique<Plane>();
    if (parameters.shape == "flat punch")
      return std::make_unique<FlatPunch>(parameters.radius);
    return std::make_unique<ExpressionStamp>(parameters.profile, parameters.radius);
  }
} // namespace dualcontact
