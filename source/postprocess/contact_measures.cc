#include <dualcontact/postprocess/postprocessor.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** Force, pressures, area and penetration of the final state, for the whole body. */
    class ContactMeasures : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"total_force", "solution", "[S L^2]", "the normal force the stamp exerts"},
          {"max_pressure", "solution", "[S]", "the largest contact pressure"},
          {"centre_pressure", "solution", "[S]", "the contact pressure at the centre x1 = x2 = 0 of the contact plane"},
          {"contact_area", "solution", "[L^2]", "the area in contact"},
          {"contact_radius", "solution", "[L]", "the radius of a disc (half-width in 2d) of that area"},
          {"in_contact", "solution", "bool", "whether any point is in contact"},
          {"max_penetration", "solution", "[L]", "the largest violation of non-penetration at the end (0 when none)"},
          {"mean_gap", "solution", "[L]", "on a periodic half-space: the mean of the deformed gap over the period"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const SurfaceState      &state      = context.state;
        const ContactConstraint &constraint = context.constraint;
        const Vector<double>    &areas      = context.engine.body().point_areas();
        const double             symmetry   = context.engine.symmetry_factor();
        const double force = total_normal_force(state.traction, constraint, areas, symmetry);
        // Force and area from the nodal values; the pressure as a field.
        const Vector<double> pressure = context.engine.body().pressure_field(state.normal_traction());
        double               max_pressure = 0, area = 0, gap_integral = 0, surface = 0;
        double               penetration  = -std::numeric_limits<double>::infinity();
        for (unsigned int k = 0; k < state.traction.n_points(); ++k)
          {
            max_pressure = std::max(max_pressure, pressure[k]);
            gap_integral += areas[k] * (constraint.gap[k] - state.displacement(k, 0));
            surface += areas[k];
            if (state.sets.in_contact(k))
              {
                area += symmetry * areas[k];
                penetration = std::max(penetration, state.displacement(k, 0) - constraint.gap[k]);
              }
          }
        // The radius of the circle with the contact's area; in 2d the half-width.
        const bool   plane_strain = context.engine.plane_strain();
        const double radius       = plane_strain ? 0.5 * area : std::sqrt(area / M_PI);
        summary.add("total_force", force);
        summary.add("max_pressure", max_pressure);
        summary.add("centre_pressure", context.engine.output().at_centre(pressure));
        summary.add("contact_area", area);
        summary.add("contact_radius", radius);
        summary.add("in_contact", area > 0);
        summary.add("max_penetration", area > 0 ? penetration : 0.);
        // Only a period's mean gap is a measure of the surfaces' separation:
        // elsewhere the mean depends on how far the grid or S_c reaches, and
        // a stamp that rises out of reach (a flat punch's wall) dominates it.
        const auto &body = context.scene.body;
        if (body.engine == Engine::half_space && body.half_space.periodic)
          summary.add("mean_gap", surface > 0 ? gap_integral / surface : 0.);

        if (!context.outcome.failure.empty())
          return {};
        if (area == 0)
          return {context.outcome.result.converged ?
                    "the stamp does not touch the surface: no contact, zero force" :
                    "no point is in contact at the last iterate (the run did not converge)"};
        const auto hertz = hertz_reference(context);
        auto       line  = [&](const std::string &label, const double value, const double reference) {
          std::ostringstream s;
          s << label << std::setw(12) << format_number(value);
          if (hertz)
            s << "   Hertz " << std::setw(12) << format_number(reference);
          return s.str();
        };
        return {line("total force    ", force, hertz ? hertz->total_force : 0),
                line("max pressure   ", max_pressure, hertz ? hertz->max_pressure : 0),
                line(plane_strain ? "half-width     " : "contact radius ", radius,
                     hertz ? hertz->contact_radius : 0)};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_contact_measures()
  {
    return std::make_unique<ContactMeasures>();
  }
} // namespace dualcontact
