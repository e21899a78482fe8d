#include <dualcontact/postprocess/postprocessor.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /**
     * Rolling: the creepages, the creep forces as fractions of f P, the
     * steps it took, and beside them Kalker's linear theory for the contact
     * area found (in plane strain Carter's creepage for the force found);
     * surface_points.csv with every point's status, traction and slip, for
     * the stick/slip map (benchmarks/rolling/run.py draws it).
     */
    class Rolling : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"rolling_mode", "run", "text", "creepage, kinematic or free (rolling scenes)"},
          {"rolling_steps", "solver", "count", "rolling steps (marching method)"},
          {"creepage_updates", "solver", "count", "creepage corrections of free rolling"},
          {"longitudinal_creepage", "solution", "[-]", "xi, given or found (free rolling)"},
          {"lateral_creepage", "solution", "[-]", "eta"},
          {"spin_creepage", "solution", "[1/L]", "phi"},
          {"creep_force_ratio_x", "solution", "[-]", "F_x / friction_limit"},
          {"creep_force_ratio_y", "solution", "[-]", "F_y / friction_limit"},
          {"carter_creepage", "reference", "[-]", "plane-strain rolling with a creepage (not a turning ball): Carter's xi = -f (a - a') / R for the force found, a' = a (1 - |F_x|/(f P))^(1/2) (doc/rolling.md)"},
          {"closed_form_applies", "reference", "bool", "rolling: whether Kalker's linear theory (Carter's in plane strain) holds for this run: nu = 0.5 (no normal-tangential coupling), and for Kalker's |F_x| <= 0.1 f P; the screen says why not"},
          {"kalker_linear_force_x", "reference", "[S L^2]", "Kalker's linear theory: -G* c^2 C11 xi, with c^2 = contact_area / pi and G* Kalker's combined shear modulus, 2 G for a rigid stamp (doc/rolling.md)"},
          {"kalker_linear_force_y", "reference", "[S L^2]", "Kalker's linear theory: -G* c^2 C22 eta + G* c^3 C23 phi (the spin's sign: doc/conventions.md)"},
          {"kalker_c11", "reference", "[-]", "Kalker's C11 at the scene's nu (the combined nu with an elastic stamp)"},
          {"kalker_c22", "reference", "[-]", "Kalker's C22 at the scene's nu"},
          {"kalker_c23", "reference", "[-]", "Kalker's C23 (spin) at the scene's nu"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const RollingParameters &rolling = context.scene.loading.rolling;
        if (!rolling.rolls())
          return {};
        const RunOutcome &outcome = context.outcome;
        const double      limit   = summary.number("friction_limit");
        const double      Fx      = summary.number("tangential_force_x");
        const double      Fy      = summary.number("tangential_force_y");
        const double      xi      = outcome.longitudinal_creepage;
        summary.add("rolling_mode", rolling_mode_choices.name(rolling.mode));
        summary.add("longitudinal_creepage", xi);
        summary.add("lateral_creepage", rolling.lateral_creepage);
        summary.add("spin_creepage", rolling.spin_creepage);
        summary.add("rolling_steps", long(outcome.rolling_steps));
        summary.add("creepage_updates", long(outcome.creepage_updates));
        summary.add("creep_force_ratio_x", limit > 0 ? Fx / limit : 0.);
        summary.add("creep_force_ratio_y", limit > 0 ? Fy / limit : 0.);
        const std::string closed_form = add_closed_forms(context, summary);
        write_points(context);
        // The steps marched mean nothing for the direct method; the closed
        // forms nothing for the kinematic mode, whose slip is not a creepage.
        std::ostringstream line;
        line << "rolling        " << std::setw(12) << rolling_mode_choices.name(rolling.mode)
             << "   creepage " << format_number(xi) << ", ";
        if (rolling.method == RollingMethod::march)
          line << outcome.rolling_steps << " rolling steps, ";
        else
          line << "steady state solved directly, ";
        line << (context.scene.contact.law->friction_bound().constant == 0 ? "F_x/(f P) = " : "F_x/(g A) = ")
             << format_number(limit > 0 ? Fx / limit : 0., 4);
        if (rolling.mode == RollingMode::kinematic)
          return {line.str()};
        return {line.str(), closed_form};
      }

    private:
      /**
       * In plane strain Carter's creepage for the force found (a cylinder's
       * strip, doc/theory.md section 4), else Kalker's linear theory for a
       * circular contact of the area found; returns the screen line. Both
       * hold where the normal and tangential problems do not couple (nu =
       * 0.5 for a rigid stamp), Kalker's also only while the slip zone is
       * small; elsewhere the line says why there is no reference.
       */
      static std::string add_closed_forms(const RunContext &context, Summary &summary)
      {
        const RollingParameters  &rolling  = context.scene.loading.rolling;
        const MaterialParameters &material = context.scene.material;
        const FrictionBound       bound    = context.scene.contact.law->friction_bound();
        const double             limit   = summary.number("friction_limit");
        const double             Fx      = summary.number("tangential_force_x");
        const double             xi      = context.outcome.longitudinal_creepage;
        const double             ratio   = limit > 0 ? std::abs(Fx) / limit : 0.;
        const bool               coupled = material.couples();
        std::ostringstream       line;
        if (context.engine.plane_strain())
          {
            const double a = summary.number("contact_radius"), R = context.scene.stamp.radius;
            const double f      = bound.slope;
            const double carter = (Fx > 0 ? -1. : 1.) * f * a * (1 - std::sqrt(1 - std::min(ratio, 1.))) / R;
            // Carter's strip is Coulomb's; a turning ball's slip is no
            // creepage, and Carter's would mean nothing.
            const bool coulomb = bound.constant == 0;
            if (rolling.mode != RollingMode::kinematic && coulomb)
              summary.add("carter_creepage", carter);
            summary.add("closed_form_applies", !coupled && coulomb);
            if (!coulomb)
              line << "Carter         no reference: it holds for Coulomb's law";
            else if (coupled)
              line << "Carter         no reference: " << coupling_reason(material);
            else
              line << "Carter         creepage " << format_number(carter)
                   << " for this F_x (stick strip at the leading edge)";
            return line.str();
          }
        const double area   = summary.number("stick_area") + summary.number("slip_area");
        const auto   kalker = ClosedForms::kalker_circular(material.combined_poisson_ratio());
        const double scale  = material.combined_shear_modulus() * area / M_PI; // G c^2, Kalker's combined G
        // c = (area / pi)^(1/2), the radius of the circle of the area found.
        // The spin term's sign is Kalker's reversed: his material flows along
        // -x, ours along +x1, and the spin's slip phi x1 is odd in x1
        // (doc/conventions.md, "Rolling").
        const double c        = std::sqrt(area / M_PI);
        const double linear_x = -scale * kalker.c11 * xi;
        const double linear_y = -scale * (kalker.c22 * rolling.lateral_creepage -
                                          c * kalker.c23 * rolling.spin_creepage);
        // The linear theory is the limit of vanishing slip: within a few per
        // cent while |F_x| <= 0.1 f P (Vermeulen-Johnson's saturation curve).
        const bool small_slip = ratio <= 0.1;
        summary.add("kalker_linear_force_x", linear_x);
        summary.add("kalker_linear_force_y", linear_y);
        summary.add("kalker_c11", kalker.c11);
        summary.add("kalker_c22", kalker.c22);
        summary.add("kalker_c23", kalker.c23);
        summary.add("closed_form_applies", !coupled && small_slip);
        if (coupled)
          line << "Kalker linear  no reference: " << coupling_reason(material);
        else if (!small_slip)
          line << "Kalker linear  no reference: it holds for small creepage, |F_x| <= 0.1 f P, and here "
                  "|F_x|/(f P) = "
               << format_number(ratio, 3);
        else
          {
            line << "Kalker linear  F_x " << format_number(linear_x);
            if (rolling.lateral_creepage != 0 || rolling.spin_creepage != 0)
              line << ", F_y " << format_number(linear_y);
            line << " (small creepage)";
          }
        return line.str();
      }

      static std::string coupling_reason(const MaterialParameters &material)
      {
        std::ostringstream s;
        s << "it assumes uncoupled normal and tangential problems, and ";
        if (material.elastic_stamp())
          s << "the two bodies' (1 - 2 nu)/G differ, so they couple (it holds for quasi-identical "
               "bodies, or with Material/Normal-tangential coupling = none)";
        else
          s << "at nu = " << material.poisson_ratio
            << " the factor 1 - 2 nu couples them for a rigid stamp (it holds at nu = 0.5)";
        return s.str();
      }

      static void write_points(const RunContext &context)
      {
        const RollingPath   path  = context.engine.rolling_path();
        const SurfaceState &state = context.state;
        if (!context.root || state.rolling_slip.n_points() != path.position.size())
          return;
        // A point's area makes its tractions forces: a quadratic element's
        // nodal tractions alternate from vertex to midpoint where the forces
        // they carry, summed, are smooth (tests/check_fem_friction.py).
        const Vector<double>            &areas = context.engine.body().point_areas();
        constexpr unsigned int           n     = 9;
        std::vector<std::vector<double>> columns(n);
        const Vector<double>             status = state.sets.status_indicator();
        for (unsigned int k = 0; k < path.position.size(); ++k)
          {
            const double row[n] = {path.position[k][0],      path.position[k][1],
                                   status[k],                0. - state.traction(k, 0),
                                   state.traction(k, 1),     state.traction(k, 2),
                                   state.rolling_slip(k, 1), state.rolling_slip(k, 2),
                                   areas[k]};
            for (unsigned int c = 0; c < n; ++c)
              columns[c].push_back(row[c]);
          }
        const char *names[n] = {"x",           "y",           "status",  "pressure", "traction_t1",
                                "traction_t2", "slip_t1",     "slip_t2", "area"};
        Columns out;
        for (unsigned int c = 0; c < n; ++c)
          out.emplace_back(names[c], columns[c]);
        write_csv(context.directory + "/surface_points.csv", out);
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_rolling()
  {
    return std::make_unique<Rolling>();
  }
} // namespace dualcontact
