#include <dualcontact/postprocess/postprocessor.h>

namespace dualcontact
{
  namespace
  {
    /** Hertz's values and the relative errors against them; the flat punch's force. */
    class ClosedFormComparison : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"closed_form_total_force", "reference", "[S L^2]", "the flat punch's force 2 a E* delta"},
          {"hertz_depth", "reference", "[L]", "the depth Hertz's theory is evaluated at"},
          {"hertz_contact_radius", "reference", "[L]", "Hertz's contact radius"},
          {"hertz_total_force", "reference", "[S L^2]", "Hertz's force"},
          {"hertz_max_pressure", "reference", "[S]", "Hertz's largest pressure"},
          {"error_total_force", "reference", "[-]", "total_force / hertz_total_force - 1"},
          {"error_max_pressure", "reference", "[-]", "max_pressure / hertz_max_pressure - 1"},
          {"error_contact_radius", "reference", "[-]", "contact_radius / hertz_contact_radius - 1"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        std::vector<std::string> lines;
        const double             E_star = context.scene.material.contact_modulus();
        const double punch = context.stamp.closed_form_force(context.outcome.depth, E_star);
        const auto  &body   = context.scene.body; // a period is no unbounded body: no punch formula
        if (punch >= 0 && !(body.engine == Engine::half_space && body.half_space.periodic))
          summary.add("closed_form_total_force", punch);
        const auto hertz = hertz_reference(context);
        if (!hertz)
          return lines;
        summary.add("hertz_depth", hertz->depth);
        summary.add("hertz_contact_radius", hertz->contact_radius);
        summary.add("hertz_total_force", hertz->total_force);
        summary.add("hertz_max_pressure", hertz->max_pressure);
        if (!std::get<bool>(summary.get("in_contact")))
          return lines;
        summary.add("error_total_force", summary.number("total_force") / hertz->total_force - 1);
        summary.add("error_max_pressure", summary.number("max_pressure") / hertz->max_pressure - 1);
        summary.add("error_contact_radius",
                    summary.number("contact_radius") / hertz->contact_radius - 1);
        if (context.outcome.failure.empty() && context.stamp.hertz_is_approximate() &&
            context.scene.body.engine == Engine::half_space)
          lines.push_back("(Hertz is the paraboloid approximation of the sphere)");
        return lines;
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_closed_form_comparison()
  {
    return std::make_unique<ClosedFormComparison>();
  }
} // namespace dualcontact
