// The shared loop on the half-space engine: primal and dual agree, the
// converged state satisfies the contact conditions (both forms of (4.1),
// the linearized one checked against an independently assembled full
// matrix), the accelerated scheme reaches the same answer in fewer
// iterations, a relative tolerance makes the run independent of the units,
// every stopping rule stops the run, and a stamp that misses the surface
// gives zero contact.

#include <dualcontact/engine/halfspace/influence_operator.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;
using test::HalfSpaceProblem;

namespace
{
  const double depth = 0.1627;

  Vector<double> difference(Vector<double> a, const Vector<double> &b)
  {
    a -= b;
    return a;
  }

  void primal_equals_dual()
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal = s.form(Algorithm::primal), dual = s.form(Algorithm::dual);
    const auto       rp = test::solve(*primal), rd = test::solve(*dual);
    CHECK(rp.result.converged && rd.result.converged);
    const double diff = difference(rp.pressure, rd.pressure).linfty_norm();
    std::cout << "primal " << rp.result.iterations << " iterations, dual " << rd.result.iterations
              << ", max |p_primal - p_dual| = " << diff << std::endl;
    CHECK(diff < 1e-6 * rp.pressure.linfty_norm());

    const Vector<double> w = primal->state().normal_displacement(), &p = rp.pressure;
    double worst_penetration = 0, worst_tension = 0, worst_complementarity = 0;
    for (unsigned k = 0; k < p.size(); ++k)
      {
        const double g        = s.constraint.gap[k];
        worst_penetration     = std::max(worst_penetration, w[k] - g);
        worst_tension         = std::max(worst_tension, p[k]);
        worst_complementarity = std::max(worst_complementarity, std::abs(p[k] * (w[k] - g)));
      }
    CHECK(worst_tension == 0);
    CHECK(worst_penetration < 1e-7);
    CHECK(worst_complementarity < 1e-8);
  }

  // The linearized condition Psi + u . grad Psi >= 0, with u from the full
  // 3N x 3N matrix assembled separately and the stamp's own Psi.
  void linearized_condition()
  {
    HalfSpaceProblem s(16, "sphere", Condition::linearized);
    auto             primal = s.form(Algorithm::primal);
    const auto       r      = test::solve(*primal);
    CHECK(r.result.converged);
    const Vector<double>   &p = r.pressure;
    const InfluenceOperator full(s.grid, SurfacePair{1., 0.3}, InfluenceComponents::all, false);
    const unsigned          n = s.grid.n_cells();
    Vector<double>          t(3 * n), u;
    for (unsigned k = 0; k < n; ++k)
      {
        // The contact force acts along the stamp normal.
        const Point<3>     x(s.points[k][0], s.points[k][1], 0.);
        const Tensor<1, 3> normal = s.stamp->level_set_gradient(x, depth);
        for (unsigned d = 0; d < 3; ++d)
          t[d * n + k] = -p[k] * normal[d] / normal.norm();
      }
    full.vmult(u, t);
    double worst_violation = 0, worst_gap_in_contact = 0, tangential = 0;
    for (unsigned k = 0; k < n; ++k)
      {
        const Point<3>     x(s.points[k][0], s.points[k][1], 0.);
        const Tensor<1, 3> grad  = s.stamp->level_set_gradient(x, depth);
        const double       value = s.stamp->level_set(x, depth) +
                             (u[k] * grad[0] + u[n + k] * grad[1] + u[2 * n + k] * grad[2]);
        worst_violation = std::max(worst_violation, -value);
        if (p[k] < 0)
          worst_gap_in_contact = std::max(worst_gap_in_contact, std::abs(value));
        tangential = std::max(tangential, std::abs(u[k]));
      }
    CHECK(worst_violation < 1e-7);
    CHECK(worst_gap_in_contact < 1e-7);
    CHECK(tangential > 1e-3); // the coupling is really there at nu = 0.3

    // It differs from the normal-gap answer, and presses harder at the centre
    // (the sphere's normal tilts, the pull-in (1-2nu) term adds to it).
    HalfSpaceProblem s2(16, "sphere", Condition::normal_gap);
    auto             normal = s2.form(Algorithm::primal);
    const auto       r2     = test::solve(*normal);
    const double     centre_linearized = -s.grid.sample(p, 0, 0);
    const double     centre_normal     = -s2.grid.sample(r2.pressure, 0, 0);
    std::cout << "centre pressure: linearized " << centre_linearized << ", normal gap "
              << centre_normal << std::endl;
    CHECK(centre_linearized > 1.02 * centre_normal);
  }

  // A flat punch has grad Psi = e3 everywhere: both conditions agree, and
  // the linearized one is recognised as needing the normal block only.
  void flat_punch_conditions_agree()
  {
    HalfSpaceProblem a(12, "flat punch", Condition::linearized), b(12, "flat punch", Condition::normal_gap);
    auto             pa = a.form(Algorithm::primal), pb = b.form(Algorithm::primal);
    CHECK(a.constraint.normal_only && b.constraint.normal_only);
    CHECK(difference(test::solve(*pa).pressure, test::solve(*pb).pressure).linfty_norm() < 1e-10);
  }

  // The accelerated (second-order) scheme reaches the same pressure, primal
  // and dual, in fewer iterations (its step is half as long: rho <= 1/lambda).
  void accelerated_scheme()
  {
    for (const Algorithm algorithm : {Algorithm::primal, Algorithm::dual})
      {
        HalfSpaceProblem s(32, "sphere", Condition::normal_gap);
        auto             form  = s.form(algorithm);
        const auto       plain = test::solve(*form);
        const auto       fast  = test::solve(*form, test::tight_settings(), "accelerated");
        const double     diff  = difference(fast.pressure, plain.pressure).linfty_norm();
        std::cout << algorithm_choices.name(algorithm) << ": first order " << plain.result.iterations
                  << " iterations, accelerated " << fast.result.iterations << ", max difference "
                  << diff << std::endl;
        CHECK(fast.result.converged);
        CHECK(diff < 1e-6 * plain.pressure.linfty_norm());
        CHECK(fast.result.iterations < plain.result.iterations);
      }

    // On a flat punch, where the momentum is never uphill and only the
    // restart on shrinking steps keeps the linear rate, the accelerated
    // scheme needs under a third of the iterations (0.27 measured; with the
    // uphill restart alone it was 0.48).
    HalfSpaceProblem s(64, "flat punch", Condition::normal_gap);
    auto             primal = s.form(Algorithm::primal);
    const auto       plain  = test::solve(*primal);
    const auto       fast   = test::solve(*primal, test::tight_settings(), "accelerated");
    std::cout << "flat punch: first order " << plain.result.iterations << " iterations, accelerated "
              << fast.result.iterations << std::endl;
    CHECK(fast.result.converged);
    CHECK(difference(fast.pressure, plain.pressure).linfty_norm() < 1e-6 * plain.pressure.linfty_norm());
    CHECK(3 * fast.result.iterations < plain.result.iterations);
  }

  // A relative tolerance makes the run independent of the units: with the
  // shear modulus 1e-9 times smaller the iteration takes the same steps and
  // every pressure is 1e-9 times smaller, under each rule. (The absolute
  // eps of the paper would stop that run after a step or two.)
  void relative_tolerance()
  {
    for (const StoppingRule rule :
         {StoppingRule::local, StoppingRule::global_change, StoppingRule::global_norm_change})
      {
        std::vector<Vector<double>> pressures;
        std::vector<unsigned int>   iterations;
        for (const double shear : {1.0, 1e-9})
          {
            HalfSpaceProblem s(16, "sphere", Condition::normal_gap, depth, shear);
            auto             primal   = s.form(Algorithm::primal);
            MonitorSettings  settings = test::tight_settings(rule);
            settings.relative_tolerance = true;
            // p^0 in the scene's own scale.
            const auto r = test::solve(*primal, settings, "first order", 0.9, shear);
            CHECK(r.result.converged);
            pressures.push_back(r.pressure);
            pressures.back() /= shear;
            iterations.push_back(r.result.iterations);
          }
        const double diff = difference(pressures[0], pressures[1]).linfty_norm();
        std::cout << "relative tolerance, " << stopping_rule_choices.name(rule) << ": "
                  << iterations[0] << " and " << iterations[1]
                  << " iterations, max scaled difference " << diff << std::endl;
        CHECK(iterations[0] == iterations[1]);
        CHECK(diff < 1e-9 * pressures[0].linfty_norm());
      }
  }

  // Every stopping rule stops the run and is named as the reason.
  void stopping_rules()
  {
    for (const StoppingRule rule :
         {StoppingRule::local, StoppingRule::global_change, StoppingRule::global_norm_change})
      {
        HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
        auto             primal = s.form(Algorithm::primal);
        const auto       r      = test::solve(*primal, test::tight_settings(rule));
        CHECK(r.result.converged);
        CHECK(r.result.stop_reason == stopping_rule_choices.name(rule));
        CHECK(r.result.last_change < 1e-9);
        std::cout << stopping_rule_choices.name(rule) << ": " << r.result.iterations
                  << " iterations" << std::endl;
      }
  }

  // A stamp that does not reach the surface: zero pressure, converged.
  void no_contact()
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap, -0.05);
    auto             primal = s.form(Algorithm::primal);
    const auto       r      = test::solve(*primal);
    CHECK(r.result.converged);
    CHECK(r.pressure.linfty_norm() == 0);
    CHECK(primal->state().sets.n_in_contact() == 0);
  }
} // namespace

int main()
{
  primal_equals_dual();
  linearized_condition();
  flat_punch_conditions_agree();
  accelerated_scheme();
  relative_tolerance();
  stopping_rules();
  no_contact();
  return test::finish();
}
