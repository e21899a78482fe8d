#include <dualcontact/stamp/stamp.h>

#include <deal.II/base/function_parser.h>

#include <cmath>

namespace dualcontact
{
  namespace
  {
    /** The height given as a muparser expression of x, y (and R). */
    class ExpressionStamp : public Stamp
    {
    public:
      ExpressionStamp(const std::string &expression, const double radius)
        : f(1)
        , scale(radius)
      {
        // Errors name their entry first ("Stamp/Profile: ..."), as
        // StampParameters::parse expects of a stamp's constructor.
        double at_origin = 0;
        try
          {
            f.initialize("x,y", expression, {{"R", radius}});
            at_origin = f.value(Point<2>(0., 0.)); // muparser may parse only now
          }
        catch (const std::exception &e)
          {
            std::string msg = e.what();
            const auto  pos = msg.find("Parser error");
            throw InputError("Stamp/Profile: cannot parse '" + expression +
                             "' as a function of x, y" +
                             (pos == std::string::npos ?
                                "" :
                                " (" + msg.substr(pos, msg.find('\n', pos) - pos) + ")"));
          }
        if (!std::isfinite(at_origin))
          throw InputError("Stamp/Profile: is not finite at x = y = 0");
      }

      double       height(const Point<2> &p) const override { return f.value(p); }
      std::string  defining_entry() const override { return "Stamp/Profile"; }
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

  void register_expression(StampRegistry &registry)
  {
    registry.add({"expression", "the height f(x,y) given by 'Profile'",
                  [](const StampParameters &p) {
                    return std::make_unique<ExpressionStamp>(p.profile, p.radius);
                  },
                  {}});
  }
} // namespace dualcontact
