// The shared projected iteration on the half-space engine: primal and dual
// agree, the converged state satisfies the contact conditions (both forms of
// (4.1), the linearized one checked against an independently assembled full
// matrix), every stopping rule stops the run, the step-size estimate matches
// the true lambda_max, too large a step is caught, the force loop hits its
// target, and a stamp that misses the surface gives zero contact.

#include <dualcontact/contact_condition.h>
#include <dualcontact/halfspace_operator.h>
#include <dualcontact/hertz.h>
#include <dualcontact/load_control.h>
#include <dualcontact/projected_iteration.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include "check.h"

using namespace dualcontact;

namespace
{
  const double G = 1, nu = 0.3, R = 1, depth = 0.1627;

  struct Setup
  {
    SurfaceGrid                        grid;
    std::unique_ptr<Stamp>             stamp;
    std::vector<Point<2>>              points;
    ContactConstraint                  constraint;
    std::unique_ptr<HalfSpaceOperator> body;

    Setup(const unsigned m, const std::string &shape, const std::string &condition,
          const double d = depth, const double shear_modulus = G)
      : grid(1.0, m)
      , stamp(make_stamp(StampParameters{shape, shape == "flat punch" ? 0.3 : R, ""}))
    {
      for (unsigned k = 0; k < grid.n_cells(); ++k)
        points.push_back(grid.centre(k));
      constraint = make_contact_constraint(points, *stamp, d, condition);
      body = std::make_unique<HalfSpaceOperator>(grid, shear_modulus, nu, constraint, false);
    }
  };

  IterationSettings settings_for(ContactProblem &problem, const double fraction = 0.9)
  {
    IterationSettings s;
    s.step           = fraction * stable_step_limit(problem);
    s.tolerance      = 1e-9;
    s.max_iterations = 50000;
    return s;
  }

  const IterationObserver quiet = [](const IterationRecord &, const SurfaceState &) {};

  Vector<double> solve(ContactProblem &problem, IterationResult &result,
                       const std::string &rule = "local")
  {
    IterationSettings s = settings_for(problem);
    s.stopping_rule     = rule;
    Vector<double> x;
    problem.initial_iterate(1., x);
    result = run_projected_iteration(problem, x, s, quiet);
    return problem.state().pressure;
  }
} // namespace

int main()
{
  // Primal and dual give the same pressure, and it is a contact solution.
  {
    Setup           s(16, "sphere", "normal gap");
    PrimalProblem   primal(*s.body, s.constraint.gap);
    DualProblem     dual(*s.body, s.constraint.gap);
    IterationResult rp, rd;
    const Vector<double> pp = solve(primal, rp), pd = solve(dual, rd);
    CHECK(rp.converged && rd.converged);
    Vector<double> diff = pp;
    diff -= pd;
    std::cout << "primal " << rp.iterations << " iterations, dual " << rd.iterations
              << ", max |p_primal - p_dual| = " << diff.linfty_norm() << std::endl;
    CHECK(diff.linfty_norm() < 1e-6 * pp.linfty_norm());

    const SurfaceState &st = primal.state();
    double worst_penetration = 0, worst_tension = 0, worst_complementarity = 0;
    for (unsigned k = 0; k < pp.size(); ++k)
      {
        const double g = s.constraint.gap[k], w = st.displacement[k];
        worst_penetration     = std::max(worst_penetration, w - g);
        worst_tension         = std::max(worst_tension, pp[k]);
        worst_complementarity = std::max(worst_complementarity, std::abs(pp[k] * (w - g)));
      }
    CHECK(worst_tension == 0);
    CHECK(worst_penetration < 1e-7);
    CHECK(worst_complementarity < 1e-8);
  }

  // The linearized condition Psi + u . grad Psi >= 0, with u from the full
  // 3N x 3N matrix assembled separately and the stamp's own Psi.
  {
    Setup           s(16, "sphere", "linearized");
    PrimalProblem   primal(*s.body, s.constraint.gap);
    IterationResult r;
    const Vector<double> p = solve(primal, r);
    CHECK(r.converged);
    const InfluenceOperator full(s.grid, G, nu, InfluenceComponents::all, false);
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
        const Tensor<1, 3> grad = s.stamp->level_set_gradient(x, depth);
        const double       value =
          s.stamp->level_set(x, depth) +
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
    Setup           s2(16, "sphere", "normal gap");
    PrimalProblem   normal(*s2.body, s2.constraint.gap);
    IterationResult r2;
    const Vector<double> p2 = solve(normal, r2);
    const double centre_linearized = -s.grid.sample(p, 0, 0), centre_normal = -s2.grid.sample(p2, 0, 0);
    std::cout << "centre pressure: linearized " << centre_linearized << ", normal gap "
              << centre_normal << std::endl;
    CHECK(centre_linearized > 1.02 * centre_normal);
  }

  // A flat punch has grad Psi = e3 everywhere: both conditions agree, and
  // the linearized one is recognised as needing the normal block only.
  {
    Setup           a(12, "flat punch", "linearized"), b(12, "flat punch", "normal gap");
    PrimalProblem   pa(*a.body, a.constraint.gap), pb(*b.body, b.constraint.gap);
    IterationResult ra, rb;
    Vector<double>  diff = solve(pa, ra);
    diff -= solve(pb, rb);
    CHECK(a.constraint.normal_only && b.constraint.normal_only);
    CHECK(diff.linfty_norm() < 1e-10);
  }

  // The accelerated (second-order) scheme reaches the same pressure, primal
  // and dual, in fewer iterations (its step is half as long: rho <= 1/lambda).
  for (const bool dual : {false, true})
    {
      Setup                           s(32, "sphere", "normal gap");
      std::unique_ptr<ContactProblem> problem =
        make_contact_problem(dual ? "dual" : "primal", *s.body, s.constraint.gap);
      IterationResult      plain, fast;
      const Vector<double> p_plain = solve(*problem, plain);
      IterationSettings    set = settings_for(*problem, 0.45);
      set.scheme               = "accelerated";
      Vector<double> x;
      problem->initial_iterate(1., x);
      fast = run_projected_iteration(*problem, x, set, quiet);
      Vector<double> diff = problem->state().pressure;
      diff -= p_plain;
      std::cout << (dual ? "dual" : "primal") << ": first order " << plain.iterations
                << " iterations, accelerated " << fast.iterations << ", max difference "
                << diff.linfty_norm() << std::endl;
      CHECK(fast.converged);
      CHECK(diff.linfty_norm() < 1e-6 * p_plain.linfty_norm());
      CHECK(fast.iterations < plain.iterations);
    }

  // On a flat punch, where the momentum is never uphill and only the
  // restart on shrinking steps keeps the linear rate, the accelerated
  // scheme needs under a third of the iterations (0.27 measured; with the
  // uphill restart alone it was 0.48).
  {
    Setup           s(64, "flat punch", "normal gap");
    PrimalProblem   primal(*s.body, s.constraint.gap);
    IterationResult plain, fast;
    const Vector<double> p_plain = solve(primal, plain);
    IterationSettings    set     = settings_for(primal, 0.45);
    set.scheme                   = "accelerated";
    Vector<double> x;
    primal.initial_iterate(1., x);
    fast                = run_projected_iteration(primal, x, set, quiet);
    Vector<double> diff = primal.state().pressure;
    diff -= p_plain;
    std::cout << "flat punch: first order " << plain.iterations << " iterations, accelerated "
              << fast.iterations << ", max difference " << diff.linfty_norm() << std::endl;
    CHECK(fast.converged);
    CHECK(diff.linfty_norm() < 1e-6 * p_plain.linfty_norm());
    CHECK(3 * fast.iterations < plain.iterations);
  }

  // A relative tolerance makes the run independent of the units: with the
  // shear modulus 1e-9 times smaller the iteration takes the same steps and
  // every pressure is 1e-9 times smaller, under each rule. (The absolute
  // eps of the paper would stop that run after a step or two.)
  for (const std::string rule : {"local", "global change", "global norm change"})
    {
      std::vector<Vector<double>> pressures;
      std::vector<unsigned int>   iterations;
      for (const double shear : {1.0, 1e-9})
        {
          Setup             s(16, "sphere", "normal gap", depth, shear);
          PrimalProblem     primal(*s.body, s.constraint.gap);
          IterationSettings set  = settings_for(primal);
          set.stopping_rule      = rule;
          set.relative_tolerance = true;
          Vector<double> x;
          primal.initial_iterate(shear, x); // p^0 in the scene's own scale
          const IterationResult r = run_projected_iteration(primal, x, set, quiet);
          CHECK(r.converged);
          pressures.push_back(primal.state().pressure);
          pressures.back() /= shear;
          iterations.push_back(r.iterations);
        }
      Vector<double> diff = pressures[0];
      diff -= pressures[1];
      std::cout << "relative tolerance, " << rule << ": " << iterations[0] << " and "
                << iterations[1] << " iterations, max scaled difference " << diff.linfty_norm()
                << std::endl;
      CHECK(iterations[0] == iterations[1]);
      CHECK(diff.linfty_norm() < 1e-9 * pressures[0].linfty_norm());
    }

  // Every stopping rule stops the run and is named as the reason.
  for (const std::string rule : {"local", "global change", "global norm change"})
    {
      Setup           s(16, "sphere", "normal gap");
      PrimalProblem   primal(*s.body, s.constraint.gap);
      IterationResult r;
      solve(primal, r, rule);
      CHECK(r.converged);
      CHECK(r.stop_reason == rule);
      CHECK(r.last_change < 1e-9);
      std::cout << rule << ": " << r.iterations << " iterations" << std::endl;
    }

  // The power-iteration step limit against the eigenvalues.
  {
    Setup                            s(12, "sphere", "normal gap");
    PrimalProblem                    primal(*s.body, s.constraint.gap);
    dealii::LAPACKFullMatrix<double> lapack(s.grid.n_cells());
    lapack = s.body->influence().assemble_dense();
    lapack.compute_eigenvalues();
    double lambda_max = 0;
    for (unsigned i = 0; i < s.grid.n_cells(); ++i)
      lambda_max = std::max(lambda_max, lapack.eigenvalue(i).real());
    const double limit = stable_step_limit(primal);
    CHECK(limit <= 2 / lambda_max);
    CHECK(limit > 0.95 * 2 / lambda_max);
  }

  // Too large a step is reported as divergence, not left to the cap.
  {
    Setup             s(16, "sphere", "normal gap");
    PrimalProblem     primal(*s.body, s.constraint.gap);
    IterationSettings set = settings_for(primal, 2.0);
    Vector<double>    x;
    primal.initial_iterate(1., x);
    const IterationResult r = run_projected_iteration(primal, x, set, quiet);
    CHECK(r.diverged && !r.converged);
    CHECK(r.iterations < 100);
  }

  // A stamp that does not reach the surface: zero pressure, converged.
  {
    Setup           s(16, "sphere", "normal gap", -0.05);
    PrimalProblem   primal(*s.body, s.constraint.gap);
    IterationResult r;
    const Vector<double> p = solve(primal, r);
    CHECK(r.converged);
    CHECK(p.linfty_norm() == 0);
  }

  // Prescribed force: the outer iteration reaches the target, and for a
  // paraboloid the depth it finds is Hertz's to within the discretisation.
  {
    Setup             s(32, "paraboloid", "normal gap");
    PrimalProblem     primal(*s.body, s.constraint.gap);
    IterationSettings set = settings_for(primal);
    Vector<double>    x;
    primal.initial_iterate(1., x);
    const double target = 0.2;
    auto         at     = [&](const double d, unsigned) {
      const ContactConstraint c = make_contact_constraint(s.points, *s.stamp, d, "normal gap");
      primal.set_gap(c.gap);
      const IterationResult r = run_projected_iteration(primal, x, set, quiet);
      return DepthSolve{-primal.state().pressure.mean_value() * s.grid.side() * s.grid.side(), r};
    };
    const ForceControlResult f = find_depth_for_force(target, 1e-6, 50, 0.01, at);
    const auto hertz = ClosedForms::hertz_from_force(R, target, ClosedForms::contact_modulus(G, nu));
    std::cout << "force control: " << f.load_steps << " load steps, depth " << f.depth
              << " (Hertz " << hertz.depth << ")" << std::endl;
    CHECK(f.converged);
    CHECK_CLOSE(f.force, target, 1e-6 * target);
    CHECK_CLOSE(f.depth, hertz.depth, 0.01 * hertz.depth);
    CHECK(f.load_steps < 15);
  }

  return test::finish();
}
