#include <dualcontact/postprocess/postprocessor.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /**
     * With a friction law: the tangential force, the largest one the
     * contact can carry (f P under Coulomb's law, g A under Tresca's), the
     * stick and slip areas, and beside them (for Coulomb's law, but for 3d
     * rolling, which has no closed form for it) Cattaneo-Mindlin's stick
     * radius c = a (1 - Q/(fP))^(1/3)
     * for the contact radius a and force ratio found (exact where the
     * normal-tangential coupling vanishes, nu = 0.5). In plane strain the
     * areas are lengths per unit thickness, the stick zone a strip of
     * half-width c = stick / 2 and Cattaneo's strip c = a (1 - Q/(fP))^(1/2)
     * (doc/friction.md), rolling Carter's stick strip of the same width at the
     * leading edge (doc/rolling.md).
     */
    class Friction : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"friction_coefficient", "solution", "[-]", "Coulomb's f (0 under Tresca's law)"},
          {"friction_bound", "solution", "[S]", "Tresca's g (0 under Coulomb's law)"},
          {"friction_limit", "solution", "[S L^2]", "the largest tangential force the contact can carry, f P + g A; the force ratios are over it"},
          {"tangential_force_x", "solution", "[S L^2]", "the tangential force along x1 the stamp exerts"},
          {"tangential_force_y", "solution", "[S L^2]", "the tangential force along x2"},
          {"tangential_force_ratio", "solution", "[-]", "|tangential force| / friction_limit"},
          {"stick_area", "solution", "[L^2]", "the area that sticks"},
          {"slip_area", "solution", "[L^2]", "the area that slips"},
          {"stick_radius", "solution", "[L]", "the radius of a disc of the stick area (plane strain: the half-width of a strip)"},
          {"cattaneo_mindlin_stick_radius", "reference", "[L]", "c = a (1 - Q/(f P))^(1/3) (plane strain: Cattaneo's strip, a (1 - Q/(f P))^(1/2)); not for 3d rolling, which has no closed form for it"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const ContactLaw &law = *context.scene.contact.law;
        if (law.n_components() == 1)
          return {};
        const SurfaceState   &state    = context.state;
        const Vector<double> &areas    = context.engine.body().point_areas();
        const double          symmetry = context.engine.symmetry_factor();
        const Tensor<1, 3> force = tangential_force(state.traction, context.constraint, areas, symmetry);
        double             stick = 0, slip = 0;
        for (unsigned int k = 0; k < state.traction.n_points(); ++k)
          {
            stick += state.sets.stick.is_element(k) ? symmetry * areas[k] : 0.;
            slip += state.sets.slip.is_element(k) ? symmetry * areas[k] : 0.;
          }
        const FrictionBound bound = law.friction_bound();
        const double        P     = summary.number("total_force");
        const double        Q     = std::hypot(force[0], force[1]);
        const double        limit = bound.limit(P, stick + slip);
        const double        ratio = limit > 0 ? Q / limit : 0.;
        const double a     = summary.number("contact_radius");
        const bool   strip = context.engine.plane_strain();
        const double c     = strip ? stick / 2 : std::sqrt(stick / M_PI);
        const double c_cm  = a * (strip ? std::sqrt(1 - std::min(ratio, 1.)) : std::cbrt(1 - std::min(ratio, 1.)));
        summary.add("friction_coefficient", bound.slope);
        summary.add("friction_bound", bound.constant);
        summary.add("friction_limit", limit);
        summary.add("tangential_force_x", force[0]);
        summary.add("tangential_force_y", force[1]);
        summary.add("tangential_force_ratio", ratio);
        summary.add("stick_area", stick);
        summary.add("slip_area", slip);
        summary.add("stick_radius", c);
        // Mindlin's stick circle is the static shift's under Coulomb's law;
        // 3d rolling has no closed form for it.
        const bool rolls_3d = !strip && context.scene.loading.rolling.rolls();
        const bool closed   = !rolls_3d && bound.constant == 0;
        if (closed)
          summary.add("cattaneo_mindlin_stick_radius", c_cm);
        if (!context.outcome.failure.empty() || P == 0)
          return {};
        std::ostringstream q, areas_line, radius;
        q << "tangential force " << std::setw(10) << format_number(force[0]) << " (x1) "
          << std::setw(10) << format_number(force[1]) << " (x2), "
          << (bound.constant == 0 ? "Q/(f P)" : "Q/(g A)") << " = " << format_number(ratio, 4);
        areas_line << "stick area     " << std::setw(12) << format_number(stick) << "   slip area "
                   << format_number(slip);
        radius << (strip ? "stick half-width " : "stick radius   ") << std::setw(strip ? 10 : 12)
               << format_number(c);
        if (closed)
          radius << (!strip ? "   Cattaneo-Mindlin " :
                     context.scene.loading.rolling.rolls() ? "   Carter " : "   Cattaneo ")
                 << format_number(c_cm);
        return {q.str(), areas_line.str(), radius.str()};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_friction()
  {
    return std::make_unique<Friction>();
  }
} // namespace dualcontact
