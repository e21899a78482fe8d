// The normal block's circulant inverse P (the preconditioner of the
// half-space conjugate gradients; doc/theory.md section 6): the same from
// the dense and the FFT paths and from either component set, symmetric,
// and spectrally equivalent to the inverse of [B] on any subset F of the
// grid: the eigenvalues of P_FF B_FF are >= 1 (P_FF is the cut of the
// inverse of a circulant whose cut is B, and a cut inverse dominates the
// inverse of the cut), and their spread stays far below [B]'s own
// condition number and grows slowly with M (about log M), which is what
// keeps the iteration count flat.

#include <dualcontact/engine/halfspace/influence_operator.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include "../../check.h"

#include <iostream>
#include <vector>

using namespace dualcontact;

namespace
{
  /** P's columns, from unit vectors. */
  dealii::FullMatrix<double> inverse_matrix(const InfluenceOperator &b, const unsigned int n)
  {
    dealii::FullMatrix<double> p(n, n);
    Vector<double>             e(n), column;
    for (unsigned int j = 0; j < n; ++j)
      {
        e    = 0;
        e[j] = 1;
        b.apply_normal_inverse(column, e);
        for (unsigned int i = 0; i < n; ++i)
          p(i, j) = column[i];
      }
    return p;
  }

  /** The extreme eigenvalues of A restricted to the rows and columns @p on. */
  std::pair<double, double> extremes(const dealii::FullMatrix<double> &a, const std::vector<unsigned int> &on)
  {
    dealii::LAPACKFullMatrix<double> cut(on.size());
    for (unsigned int i = 0; i < on.size(); ++i)
      for (unsigned int j = 0; j < on.size(); ++j)
        cut(i, j) = a(on[i], on[j]);
    cut.compute_eigenvalues();
    double low = 1e300, high = 0;
    for (unsigned int i = 0; i < on.size(); ++i)
      low = std::min(low, cut.eigenvalue(i).real()), high = std::max(high, cut.eigenvalue(i).real());
    return {low, high};
  }

  /** The eigenvalues of P_FF B_FF (similar to a symmetric positive matrix: real). */
  std::pair<double, double> preconditioned_extremes(const dealii::FullMatrix<double> &p,
                                                    const dealii::FullMatrix<double> &b,
                                                    const std::vector<unsigned int>  &on)
  {
    const unsigned int         k = on.size();
    dealii::FullMatrix<double> pf(k, k), bf(k, k), product(k, k);
    for (unsigned int i = 0; i < k; ++i)
      for (unsigned int j = 0; j < k; ++j)
        pf(i, j) = p(on[i], on[j]), bf(i, j) = b(on[i], on[j]);
    pf.mmult(product, bf);
    std::vector<unsigned int> all(k);
    for (unsigned int i = 0; i < k; ++i)
      all[i] = i;
    return extremes(product, all);
  }
} // namespace

int main()
{
  const double G = 0.8, nu = 0.3;
  double       previous_spread = 0;
  for (const unsigned int m : {6u, 12u, 24u})
    {
      const SurfaceGrid       grid(1.0, m);
      const unsigned int      n = grid.n_cells();
      const InfluenceOperator dense(grid, SurfacePair{G, nu}, InfluenceComponents::normal_only, false);
      const InfluenceOperator fft(grid, SurfacePair{G, nu}, InfluenceComponents::normal_only, true);
      const InfluenceOperator fft_all(grid, SurfacePair{G, nu}, InfluenceComponents::all, true);
      const auto              p = inverse_matrix(fft, n);

      // One operator, whichever path made it.
      double largest = 0, gap_dense = 0, gap_all = 0, asymmetry = 0;
      const auto p_dense = inverse_matrix(dense, n), p_all = inverse_matrix(fft_all, n);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            largest   = std::max(largest, std::abs(p(i, j)));
            gap_dense = std::max(gap_dense, std::abs(p(i, j) - p_dense(i, j)));
            gap_all   = std::max(gap_all, std::abs(p(i, j) - p_all(i, j)));
            asymmetry = std::max(asymmetry, std::abs(p(i, j) - p(j, i)));
          }
      CHECK(gap_dense <= 1e-12 * largest);
      CHECK(gap_all <= 1e-12 * largest);
      CHECK(asymmetry <= 1e-12 * largest);

      // The whole grid, and a disc inside it (a contact set).
      std::vector<unsigned int> whole, disc;
      for (unsigned int k = 0; k < n; ++k)
        {
          whole.push_back(k);
          if (grid.centre(k).norm() < 0.35)
            disc.push_back(k);
        }
      const dealii::FullMatrix<double> b = dense.assemble_dense();
      for (const auto *set : {&whole, &disc})
        {
          const auto [low, high]     = preconditioned_extremes(p, b, *set);
          const auto [b_low, b_high] = extremes(b, *set);
          std::cout << "M = " << m << (set == &whole ? ", whole grid" : ", disc") << ": P B in ["
                    << low << ", " << high << "], spread " << high / low << "; B's own "
                    << b_high / b_low << std::endl;
          CHECK(low >= 1 - 1e-9);
          CHECK(high / low < 0.5 * b_high / b_low);
          if (set == &whole)
            {
              // Slow growth: a doubling of M adds less than a third.
              if (previous_spread > 0)
                CHECK(high / low < 1.33 * previous_spread);
              previous_spread = high / low;
            }
        }
    }
  return test::finish();
}
