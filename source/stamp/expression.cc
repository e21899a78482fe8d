#include <dualcontact/stamp/stamp.h>

#include <deal.II/base/function_parser.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** " (muparser: Unexpected end of formula at position 5)" from deal.II's diagnosis, or "". */
    std::string muparser_message(const std::string &diagnosis)
    {
      const auto field = [&](const std::string &name) {
        const auto at = diagnosis.find(name + ":");
        if (at == std::string::npos)
          return std::string();
        const auto open = diagnosis.find('<', at), close = diagnosis.find('>', open);
        return open == std::string::npos || close == std::string::npos ?
                 std::string() :
                 diagnosis.substr(open + 1, close - open - 1);
      };
      const std::string message = field("Message"), position = field("Position");
      if (message.empty())
        return {};
      const bool placed = position.empty() || message.find("position") != std::string::npos;
      return " (muparser: " + message + (placed ? "" : " at position " + position) + ")";
    }

    /** The height given as a muparser expression of x, y (and R). */
    class ExpressionStamp : public Stamp
    {
    public:
      ExpressionStamp(const std::string &expression, const double radius)
        : f(1)
        , scale(radius)
      {
        // Errors name their entry first ("Stamp/Expression/Profile: ..."), as
        // StampParameters::parse expects of a stamp's constructor.
        // deal.II prints muparser's diagnosis to std::cerr as five lines
        // before it throws; catch them, and keep muparser's message for our
        // one line.
        double             at_origin = 0;
        std::ostringstream diagnosis;
        std::streambuf    *screen = std::cerr.rdbuf(diagnosis.rdbuf());
        try
          {
            f.initialize("x,y", expression, {{"R", radius}});
            at_origin = f.value(Point<2>(0., 0.)); // muparser may parse only now
            std::cerr.rdbuf(screen);
          }
        catch (const std::exception &)
          {
            std::cerr.rdbuf(screen);
            throw InputError("Stamp/Expression/Profile: cannot parse '" + expression + "' as a function of x, y" +
                             muparser_message(diagnosis.str()));
          }
        if (!std::isfinite(at_origin))
          throw InputError("Stamp/Expression/Profile: is not finite at x = y = 0");
      }

      double       height(const Point<2> &p) const override { return f.value(p); }
      std::string  defining_entry() const override { return "Stamp/Expression/Profile"; }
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
    registry.add({"expression", "the height f(x,y) given by Expression/Profile",
                  [](const StampParameters &p, ParameterHandler &prm) {
                    prm.enter_subsection("Expression");
                    const std::string profile = prm.get("Profile");
                    prm.leave_subsection();
                    return std::make_unique<ExpressionStamp>(profile, p.radius);
                  },
                  [](ParameterHandler &prm) {
                    prm.enter_subsection("Expression");
                    prm.declare_entry("Profile", "(x^2 + y^2) / (2 * R)", dealii::Patterns::Anything(),
                                      "[L] The height f(x,y) >= 0 of the stamp surface above its "
                                      "lowest point, a muparser expression in x, y (and the "
                                      "constant R = Stamp/Radius).");
                    prm.leave_subsection();
                  }});
  }
} // namespace dualcontact
