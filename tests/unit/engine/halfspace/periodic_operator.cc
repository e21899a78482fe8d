// The periodic half-space's normal block (doc/theory.md section 12), each
// property from a source of its own:
// - a sampled Fourier mode p = cos(q . x) on the grid is an eigenvector with
//   Johnson's eigenvalue 2 / (E* |q|), E* = E / (1 - nu^2) (Contact
//   Mechanics, 1985, chapter 13), so the spectral block is the continuum's
//   on every resolved wavelength; an elastic stamp adds its own 2 / (E_s* |q|);
// - a uniform pressure gives the uniform displacement mean_compliance() p,
//   which is L (1 - nu) / (2 pi G), the spring of the longest wavelength;
// - the operator is symmetric, positive definite and translation invariant
//   across the period's edges (a circulant), and its circulant inverse
//   is exact;
// - a long period approaches the free half-space: the displacement
//   differences near a loaded cell agree with Love's free grid within the
//   spectral collocation's own error, which falls as the cell shrinks.

#include <dualcontact/engine/halfspace/influence_operator.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include "../../check.h"

#include <cmath>
#include <iostream>

using namespace dualcontact;

namespace
{
  /** The largest |a - s b| over the grid, relative to max |s b|. */
  double relative_mismatch(const Vector<double> &a, const Vector<double> &b, const double s)
  {
    double worst = 0, scale = 0;
    for (unsigned int k = 0; k < a.size(); ++k)
      worst = std::max(worst, std::abs(a[k] - s * b[k])), scale = std::max(scale, std::abs(s * b[k]));
    return worst / scale;
  }

  void check_modes(const double G, const double nu, const double stamp_G, const double stamp_nu)
  {
    const double      side = 2.5;
    const SurfaceGrid grid(side, 16);
    const InfluenceOperator b(grid, SurfacePair{G, nu, stamp_G, stamp_nu}, InfluenceComponents::normal_only,
                              true, FftPlanning::estimate, 1, true);
    CHECK(b.is_periodic());
    // 1 / E* of the pair: (1 - nu^2) / E of each body, E = 2 G (1 + nu).
    const double compliance = (1 - nu * nu) / (2 * G * (1 + nu)) +
                              (stamp_G > 0 ? (1 - stamp_nu * stamp_nu) / (2 * stamp_G * (1 + stamp_nu)) : 0.);
    for (const auto &k : std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {2, 3}, {7, -1}, {8, 8}})
      {
        const double   q1 = 2 * M_PI * k.first / side, q2 = 2 * M_PI * k.second / side;
        Vector<double> p(grid.n_cells()), u;
        for (unsigned int c = 0; c < grid.n_cells(); ++c)
          p[c] = std::cos(q1 * grid.centre(c)[0] + q2 * grid.centre(c)[1] + 0.3);
        b.vmult(u, p);
        const double eigenvalue = 2 * compliance / std::hypot(q1, q2);
        const double mismatch   = relative_mismatch(u, p, eigenvalue);
        CHECK(mismatch < 1e-12);
        if (!(mismatch < 1e-12))
          std::cout << "mode (" << k.first << ", " << k.second << "): mismatch " << mismatch << std::endl;
      }
    // The mean mode: the spring L (1 - nu) / (2 pi G) of each body.
    const double spring = side * ((1 - nu) / (2 * M_PI * G) + (stamp_G > 0 ? (1 - stamp_nu) / (2 * M_PI * stamp_G) : 0.));
    CHECK_CLOSE(b.mean_compliance(), spring, 1e-14 * spring);
    Vector<double> uniform(grid.n_cells()), u;
    uniform = 2.;
    b.vmult(u, uniform);
    CHECK(relative_mismatch(u, uniform, spring) < 1e-12);
  }

  void check_matrix()
  {
    const unsigned int      m = 6;
    const SurfaceGrid       grid(1.0, m);
    const InfluenceOperator b(grid, SurfacePair{0.8, 0.3}, InfluenceComponents::normal_only, false,
                              FftPlanning::estimate, 1, true);
    const dealii::FullMatrix<double> a = b.assemble_dense();
    const unsigned int               n = grid.n_cells();
    double                           asymmetry = 0, shift = 0, scale = a.linfty_norm();
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          asymmetry = std::max(asymmetry, std::abs(a(i, j) - a(j, i)));
          // Both cells moved by (1, 2) cells, wrapping around the period.
          const auto moved = [&](const unsigned int c) {
            return grid.index((c % m + 1) % m, (c / m + 2) % m);
          };
          shift = std::max(shift, std::abs(a(moved(i), moved(j)) - a(i, j)));
        }
    CHECK(asymmetry < 1e-13 * scale);
    CHECK(shift < 1e-13 * scale);
    dealii::LAPACKFullMatrix<double> l(n);
    l = a;
    l.compute_eigenvalues();
    double lowest = 1e300;
    for (unsigned int i = 0; i < n; ++i)
      lowest = std::min(lowest, l.eigenvalue(i).real());
    CHECK(lowest > 0);
    // The inverse is exact: B P u = u.
    Vector<double> u(n), t, back;
    for (unsigned int i = 0; i < n; ++i)
      u[i] = std::sin(1.7 * i) + 0.2;
    b.apply_normal_inverse(t, u);
    b.vmult(back, t);
    CHECK(relative_mismatch(back, u, 1.) < 1e-12);
  }

  /**
   * Displacement differences u(centre) - u(r) near a loaded centre cell,
   * periodic against the free grid (Love's rectangles) of M x M cells: the
   * largest mismatch relative to the free centre value.
   */
  double free_limit_mismatch(const unsigned int m)
  {
    const SurfaceGrid       grid(1.0, m);
    const SurfacePair       pair{1.0, 0.3};
    const InfluenceOperator periodic(grid, pair, InfluenceComponents::normal_only, true,
                                     FftPlanning::estimate, 1, true);
    const InfluenceOperator free(grid, pair, InfluenceComponents::normal_only, true);
    // A square patch of side 1/8 loaded at the middle of the grid.
    Vector<double> p(grid.n_cells()), up, uf;
    const unsigned int patch = m / 16;
    for (unsigned int j = m / 2 - patch; j < m / 2 + patch; ++j)
      for (unsigned int i = m / 2 - patch; i < m / 2 + patch; ++i)
        p[grid.index(i, j)] = 1;
    periodic.vmult(up, p);
    free.vmult(uf, p);
    const unsigned int centre = grid.index(m / 2, m / 2);
    double             worst  = 0;
    for (unsigned int r = 1; r <= 2 * patch; ++r)
      {
        const unsigned int k = grid.index(m / 2 + r, m / 2);
        worst = std::max(worst, std::abs((up[centre] - up[k]) - (uf[centre] - uf[k])));
      }
    return worst / uf[centre];
  }
} // namespace

int main()
{
  check_modes(1.0, 0.3, 0, 0.5);
  check_modes(0.8, 0.45, 2.5, 0.2); // an elastic stamp adds its compliance
  check_matrix();
  // The free limit: the loaded patch is 1/8 of the period and holds 16 x 16
  // cells at M = 64, 64 x 64 at M = 256. The periodic images' field is
  // smooth near the patch; the collocation's error at the patch's edges
  // falls as the cell shrinks: 0.4 % at M = 64, 0.12 % at M = 256 here.
  const double coarse = free_limit_mismatch(64), fine = free_limit_mismatch(256);
  std::cout << "free limit: mismatch " << coarse << " at M = 64, " << fine << " at M = 256" << std::endl;
  CHECK(coarse < 0.01);
  CHECK(fine < 0.5 * coarse);
  return test::finish();
}
