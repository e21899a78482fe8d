// The assembled influence matrix [B]: symmetric and positive definite
// (Betti; doc/theory.md section 1), the FFT path equal to the dense one for
// odd and even M and both component sets, and the spectrum facts the step
// size rests on (lambda_max bounded, lambda_min ~ h).

#include <dualcontact/engine/halfspace/influence_operator.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include <random>

#include "../../check.h"
#include "matrix_facts.h"

using namespace dualcontact;


int main()
{
  const double G = 0.8, nu = 0.3;

  // Symmetry and definiteness of the full 3N x 3N matrix.
  for (const unsigned m : {4u, 7u})
    {
      const SurfaceGrid          grid(1.0, m);
      const InfluenceOperator    b(grid, SurfacePair{G, nu}, InfluenceComponents::all, false);
      const dealii::FullMatrix<double> matrix = b.assemble_dense();
      CHECK(test::relative_asymmetry(matrix) <= 1e-14);
      CHECK(test::smallest_eigenvalue(matrix) > 0);
    }

  // FFT against dense, random tractions.
  std::mt19937                           rng(42);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (const unsigned m : {5u, 8u, 13u})
    for (const auto which : {InfluenceComponents::normal_only, InfluenceComponents::all})
      {
        const SurfaceGrid       grid(0.7, m);
        const InfluenceOperator dense(grid, SurfacePair{G, nu}, which, false);
        const InfluenceOperator fft(grid, SurfacePair{G, nu}, which, true);
        CHECK(fft.uses_fft() && !dense.uses_fft());
        Vector<double> t(dense.n_components() * grid.n_cells()), u1, u2;
        for (auto &v : t)
          v = uniform(rng);
        dense.vmult(u1, t);
        fft.vmult(u2, t);
        u2 -= u1;
        CHECK(u2.linfty_norm() <= 1e-12 * u1.linfty_norm());
      }

  // Normal block: lambda_max stays bounded as the grid is refined while
  // lambda_min falls like h, so the condition number grows like M.
  std::vector<double> conditions, lambda_maxes;
  for (const unsigned m : {8u, 16u, 32u})
    {
      const SurfaceGrid                grid(1.0, m);
      const InfluenceOperator          b(grid, SurfacePair{G, nu}, InfluenceComponents::normal_only, false);
      dealii::LAPACKFullMatrix<double> lapack(grid.n_cells());
      lapack = b.assemble_dense();
      lapack.compute_eigenvalues();
      double lo = 1e300, hi = 0;
      for (unsigned i = 0; i < grid.n_cells(); ++i)
        lo = std::min(lo, lapack.eigenvalue(i).real()),
        hi = std::max(hi, lapack.eigenvalue(i).real());
      conditions.push_back(hi / lo);
      lambda_maxes.push_back(hi);
    }
  CHECK(lambda_maxes[2] < 1.1 * lambda_maxes[0]);
  const double rate = std::log2(conditions[2] / conditions[1]);
  std::cout << "condition numbers " << conditions[0] << " " << conditions[1] << " "
            << conditions[2] << ", rate " << rate << std::endl;
  CHECK_CLOSE(rate, 1.0, 0.15);

  return test::finish();
}
