#include <dualcontact/stamp/stamp.h>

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
    // A surface that is not a number above x is the user's to fix, not
    // "out of reach": pass it on for the run to refuse.
    if (const double above = height(Point<2>(x[0], x[1])); std::isnan(above))
      return above;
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

  void StampParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Stamp");
    prm.declare_entry("Shape", "sphere", dealii::Patterns::Selection(stamp_registry().selection()),
                      "The rigid stamp, its lowest point on the axis x = y = 0. " +
                        stamp_registry().documentation() + ".");
    prm.declare_entry("Radius", "1", dealii::Patterns::Double(0),
                      "[L] R: radius of the sphere or paraboloid, or of the "
                      "flat punch.");
    stamp_registry().declare_parameters(prm);
    prm.leave_subsection();
  }

  void StampParameters::parse(ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Stamp");
    shape  = prm.get("Shape");
    radius = prm.get_double("Radius");
    require(radius > 0, locate, "Stamp/Radius", "must be > 0");
    // A stamp that cannot be built (a profile that does not parse) is the
    // user's mistake: its constructor says which entry is at fault.
    try
      {
        stamp = stamp_registry().create(shape, *this, prm);
        prm.leave_subsection();
      }
    catch (const InputError &e)
      {
        prm.leave_subsection();
        const std::string what = e.what();
        const auto        colon = what.find(": ");
        throw entry_error(locate, what.substr(0, colon), what.substr(colon + 2));
      }
  }

  std::shared_ptr<const Stamp> make_stamp(const StampParameters &parameters)
  {
    if (parameters.stamp)
      return parameters.stamp;
    ParameterHandler prm;
    StampParameters::declare(prm);
    prm.enter_subsection("Stamp");
    return stamp_registry().create(parameters.shape, parameters, prm);
  }
} // namespace dualcontact
