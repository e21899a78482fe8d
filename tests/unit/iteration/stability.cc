// Numerical stability at the extremes (the paper's Section 3):
// - the first-order step against the spectra: below 2 / lambda_max of the
//   whole compliance it converges; above 2 / lambda_c, lambda_c that of the
//   compliance restricted to the final contact set, it is reported as
//   divergent well before the cap;
// - the shear modulus over 12 decades: the pressure scales exactly with it;
// - the data perturbed by 1e-10 (the depth) moves the force by the same
//   order: the converged problem is well conditioned.

#include "../check.h"
#include "../halfspace_problem.h"

#include <cmath>

using namespace dualcontact;
using test::HalfSpaceProblem;

namespace
{
  /** lambda_max of the compliance on the points of @p in_contact only (power iteration). */
  double restricted_lambda_max(Formulation &form, const std::vector<bool> &in_contact)
  {
    const unsigned int n = form.n_points();
    SurfaceField       v(n, 1), w;
    for (unsigned int k = 0; k < n; ++k)
      v(k, 0) = in_contact[k] ? 1. + 0.1 * std::sin(k) : 0.;
    double lambda = 0;
    for (unsigned int it = 0; it < 200; ++it)
      {
        v.values() /= v.values().l2_norm();
        form.apply_linear(v, w);
        for (unsigned int k = 0; k < n; ++k)
          w(k, 0) = in_contact[k] ? w(k, 0) : 0.;
        lambda = w.values() * v.values();
        v      = w;
      }
    return lambda;
  }

  IterationResult first_order_at(Formulation &form, const double rho, const unsigned int cap)
  {
    MonitorSettings settings = test::tight_settings();
    settings.max_iterations  = cap;
    auto               scheme = scheme_registry().create("first order");
    ConvergenceMonitor monitor(settings, scheme->traits.monotone);
    SurfaceField       x;
    form.initial_iterate(1., x);
    return run_iteration(form, *scheme, monitor, rho, x, [](const IterationRecord &, const SurfaceState &) {});
  }

  /** Pressure at depth @p depth, shear modulus @p G: CG to a relative 1e-14. */
  Vector<double> pressure(const double G, const double depth)
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap, depth, G);
    auto             primal   = s.form(Algorithm::primal);
    MonitorSettings  settings = test::tight_settings();
    settings.relative_tolerance = true;
    settings.tolerance          = 1e-14;
    const auto r = test::solve(*primal, settings, "conjugate gradient", 1., G);
    CHECK(r.result.converged);
    return r.pressure;
  }
} // namespace

int main()
{
  {
    HalfSpaceProblem s(16, "sphere", Condition::normal_gap);
    auto             primal = s.form(Algorithm::primal);
    test::solve(*primal);
    std::vector<bool> contact(s.grid.n_cells());
    for (unsigned int k = 0; k < contact.size(); ++k)
      contact[k] = primal->state().sets.in_contact(k);
    const double lambda_c    = restricted_lambda_max(*primal, contact);
    const double lambda_full = largest_eigenvalue(*primal, 200);
    std::cout << "lambda_max: whole grid " << lambda_full << ", final contact set " << lambda_c
              << std::endl;
    CHECK(lambda_c < lambda_full);
    // Below the whole grid's limit the projected step is an averaged map:
    // it converges. Above the contact set's limit the iteration is unstable
    // even near the solution: it must be caught, well before the cap. In
    // between it is measured, not promised (benchmarks/stability/README.md).
    const auto below = first_order_at(*primal, 0.95 * 2 / lambda_full, 20000);
    const auto above = first_order_at(*primal, 1.05 * 2 / lambda_c, 20000);
    std::cout << "0.95 x 2/lambda_max: " << below.stop_reason << " after " << below.iterations
              << "; 1.05 x 2/lambda_c: " << above.stop_reason << " after " << above.iterations
              << std::endl;
    CHECK(below.converged);
    CHECK(above.diverged && above.iterations < 500);
  }

  // mu over 12 decades: p(G) / G is one field to round-off.
  {
    const Vector<double> reference = pressure(1., 0.1627);
    for (const double G : {1e-6, 1e6})
      {
        Vector<double> scaled = pressure(G, 0.1627);
        scaled /= G;
        scaled -= reference;
        const double difference = scaled.linfty_norm() / reference.linfty_norm();
        std::cout << "G = " << G << ": |p/G - p(1)| / |p(1)| = " << difference << std::endl;
        CHECK(difference < 1e-12);
      }
  }

  // The depth perturbed by 1e-10: the force moves by the same order
  // (Hertz: F ~ delta^(3/2), so by 1.5e-10).
  {
    const double   delta = 0.1627, relative = 1e-10;
    const double   f0 = pressure(1., delta).l1_norm();
    const double   f1 = pressure(1., delta * (1 + relative)).l1_norm();
    const double   amplification = (f1 / f0 - 1) / relative;
    std::cout << "depth perturbed by 1e-10: force moves by " << amplification
              << " times that" << std::endl;
    CHECK(amplification > 0.5 && amplification < 5);
  }
  return test::finish();
}
