#pragma once

/**
 * @file
 * @brief A frictionless contact problem on the half-space grid, put together
 * the way the application does it, for the unit tests of the iteration.
 */

#include <dualcontact/contact/constraint.h>
#include <dualcontact/contact/formulation.h>
#include <dualcontact/engine/halfspace/operator.h>
#include <dualcontact/iteration/driver.h>
#include <dualcontact/iteration/spectrum.h>

#include <deal.II/base/parameter_handler.h>

namespace test
{
  using namespace dualcontact;

  inline const ContactLaw &frictionless()
  {
    static dealii::ParameterHandler prm;
    static const auto               law = contact_law_registry().create("frictionless", prm);
    return *law;
  }

  /** The law @p name with its one entry @p entry of subsection @p subsection at @p value, made as a scene makes it. */
  inline std::unique_ptr<ContactLaw> friction_law(const std::string &name, const std::string &subsection,
                                                  const std::string &entry, const double value)
  {
    dealii::ParameterHandler prm;
    contact_law_registry().declare_parameters(prm);
    prm.enter_subsection(subsection);
    prm.set(entry, value);
    prm.leave_subsection();
    return contact_law_registry().create(name, prm);
  }

  /** The Coulomb law with friction coefficient @p f. */
  inline std::unique_ptr<ContactLaw> coulomb(const double f)
  {
    return friction_law("coulomb", "Coulomb", "Friction coefficient", f);
  }

  /** Tresca's law with the bound @p g. */
  inline std::unique_ptr<ContactLaw> tresca(const double g)
  {
    return friction_law("tresca", "Tresca", "Friction bound", g);
  }

  /** The expression stamp of height @p profile (R = 1), made from its own entry. */
  inline StampParameters expression_stamp(const std::string &profile)
  {
    dealii::ParameterHandler prm;
    StampParameters::declare(prm);
    prm.enter_subsection("Stamp");
    prm.enter_subsection("Expression");
    prm.set("Profile", profile);
    prm.leave_subsection();
    StampParameters parameters{"expression", 1.};
    parameters.stamp = stamp_registry().create("expression", parameters, prm);
    return parameters;
  }

  /** The stamp @p shape (R = 1, or a punch of radius 0.3) on an M x M grid of side 1. */
  struct HalfSpaceProblem
  {
    SurfaceGrid                        grid;
    std::shared_ptr<const Stamp>       stamp;
    std::vector<Point<2>>              points;
    ContactConstraint                  constraint;
    std::unique_ptr<HalfSpaceOperator> body;

    HalfSpaceProblem(const unsigned m, const std::string &shape, const Condition condition,
                     const double depth = 0.1627, const double shear_modulus = 1,
                     const double poisson_ratio = 0.3, const bool use_fft = false)
      : grid(1.0, m)
      , stamp(make_stamp(StampParameters{shape, shape == "flat punch" ? 0.3 : 1.}))
    {
      for (unsigned k = 0; k < grid.n_cells(); ++k)
        points.push_back(grid.centre(k));
      constraint = make_contact_constraint(points, *stamp, depth, condition);
      body = std::make_unique<HalfSpaceOperator>(grid, SurfacePair{shear_modulus, poisson_ratio}, constraint, 1,
                                                 use_fft);
    }

    std::unique_ptr<Formulation> form(const Algorithm algorithm) const
    {
      return make_formulation(algorithm, *body, frictionless(), constraint.gap);
    }
  };

  /** What a solve gives back. */
  struct Solution
  {
    IterationResult result;
    Vector<double>  pressure;
  };

  /** The tests' monitor: local rule, eps = 1e-9 absolute, a high cap. */
  inline MonitorSettings tight_settings(const StoppingRule rule = StoppingRule::local)
  {
    MonitorSettings s;
    s.stopping_rule  = rule;
    s.tolerance      = 1e-9;
    s.max_iterations = 50000;
    return s;
  }

  /** Iterate @p form from its initial iterate with @p scheme at @p fraction of its stable step. */
  inline Solution solve(Formulation &form, const MonitorSettings &settings = tight_settings(),
                        const std::string &scheme_name = "first order",
                        const double fraction = 0.9, const double initial_pressure = 1.)
  {
    auto scheme = scheme_registry().create(scheme_name);
    const double       rho = fraction * scheme->traits.stable_step_factor * stable_step_limit(form);
    ConvergenceMonitor monitor(settings, scheme->traits.monotone);
    SurfaceField       x;
    form.initial_iterate(initial_pressure, x);
    const IterationResult r =
      run_iteration(form, *scheme, monitor, rho, x, [](const IterationRecord &, const SurfaceState &) {});
    return {r, form.state().normal_traction()};
  }
} // namespace test
