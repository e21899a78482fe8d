// The Love/Cerruti closed forms for a uniformly loaded rectangle against
// numerical quadrature of the point-load kernels, plus the identities they
// must satisfy (Betti, the centre value 4 h asinh(1), the directions).

#include <dualcontact/engine/halfspace/kernels.h>

#include <deal.II/base/quadrature_lib.h>

#include "../../check.h"

using namespace dualcontact;

namespace
{
  const double G = 1.3, nu = 0.27;

  /**
   * Integral of the point kernel over the rectangle with one corner at the
   * field point (0, 0) and the other at (a, b), signed as a and b. The kernels
   * are homogeneous of degree -1, so Duffy's map of each of the two triangles
   * onto the unit square removes the singularity; Gauss-Legendre then
   * converges fast. Independent of the closed forms.
   */
  double corner_rectangle(unsigned alpha, unsigned beta, double a, double b)
  {
    if (a == 0 || b == 0)
      return 0;
    const dealii::QGauss<1> q(40);
    double                  sum = 0;
    // Triangle 1: (0,0), (a,0), (a,b): x = a s, y = b s t, |J| = |a b| s.
    // Triangle 2: (0,0), (0,b), (a,b): x = a s t, y = b s.
    for (unsigned i = 0; i < q.size(); ++i)
      for (unsigned j = 0; j < q.size(); ++j)
        {
          const double s = q.point(i)[0], t = q.point(j)[0];
          const double w = q.weight(i) * q.weight(j) * std::abs(a * b) * s;
          // The source sits at (xi, eta); the kernel depends on field - source.
          sum += w * HalfSpaceKernels::point_load(alpha, beta, -a * s, -b * s * t, G, nu);
          sum += w * HalfSpaceKernels::point_load(alpha, beta, -a * s * t, -b * s, G, nu);
        }
    return sum;
  }

  /** Quadrature over |xi| <= ha, |eta| <= hb for the field point (x, y). */
  double quadrature(unsigned alpha, unsigned beta, double x, double y, double ha,
                    double hb)
  {
    // Inclusion-exclusion over rectangles with a corner at the field point.
    auto F = [&](double X, double Y) { return corner_rectangle(alpha, beta, X - x, Y - y); };
    auto sgn = [](double v) { return v < 0 ? -1. : 1.; };
    auto G_ = [&](double X, double Y) { return sgn(X - x) * sgn(Y - y) * F(X, Y); };
    return G_(ha, hb) - G_(-ha, hb) - G_(ha, -hb) + G_(-ha, -hb);
  }
} // namespace

int main()
{
  // Field points: centre, inside, on an edge, at a corner, near and far.
  const double points[][2] = {{0, 0},     {0.13, -0.21}, {0.5, 0.1}, {0.5, 0.25},
                              {0.71, 0.4}, {-1.3, 0.6},  {2.5, -3.1}, {0., 0.8}};
  const double ha = 0.5, hb = 0.25;
  for (unsigned alpha = 0; alpha < 3; ++alpha)
    for (unsigned beta = 0; beta < 3; ++beta)
      for (const auto &p : points)
        {
          const double closed = HalfSpaceKernels::rectangle_load(alpha, beta, p[0], p[1],
                                                                 ha, hb, G, nu);
          const double numeric = quadrature(alpha, beta, p[0], p[1], ha, hb);
          CHECK(std::isfinite(closed));
          CHECK_CLOSE(closed, numeric, 1e-9 * (1 + std::abs(numeric)));
        }

  // The centre of a square of side h: S = 4 h asinh(1).
  const double h = 0.37;
  CHECK_CLOSE(HalfSpaceKernels::rectangle_load(2, 2, 0, 0, h / 2, h / 2, G, nu),
              (1 - nu) / (2 * M_PI * G) * 4 * h * std::asinh(1.), 1e-14);

  // Betti at the point-load level: u_a(x; force b at 0) = u_b(0; force a at x).
  for (unsigned alpha = 0; alpha < 3; ++alpha)
    for (unsigned beta = 0; beta < 3; ++beta)
      CHECK_CLOSE(HalfSpaceKernels::point_load(alpha, beta, 0.3, -0.7, G, nu),
                  HalfSpaceKernels::point_load(beta, alpha, -0.3, 0.7, G, nu), 1e-15);

  // Directions: a normal load pulls surface points towards it and pushes the
  // surface into the body; nu = 0.5 removes the coupling.
  CHECK(HalfSpaceKernels::point_load(0, 2, 0.4, 0, G, nu) < 0);
  CHECK(HalfSpaceKernels::point_load(2, 2, 0.4, 0, G, nu) > 0);
  CHECK(HalfSpaceKernels::point_load(0, 0, 0.4, 0, G, nu) > 0);
  CHECK_CLOSE(HalfSpaceKernels::rectangle_load(0, 2, 0.8, 0.1, ha, hb, G, 0.5), 0, 1e-15);

  return test::finish();
}
