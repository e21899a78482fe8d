// The power-iteration step limit and the Lanczos extremes against the
// eigenvalues of the dense [B], for the primal form (compliance) and the dual
// one (its inverse), on the whole grid and restricted to a disc of cells.

#include <deal.II/lac/lapack_full_matrix.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

namespace
{
  std::pair<double, double> dense_extremes(const dealii::FullMatrix<double> &b)
  {
    dealii::LAPACKFullMatrix<double> lapack(b.m());
    lapack = b;
    lapack.compute_eigenvalues();
    double low = 1e300, high = -1e300;
    for (unsigned i = 0; i < b.m(); ++i)
      {
        low  = std::min(low, lapack.eigenvalue(i).real());
        high = std::max(high, lapack.eigenvalue(i).real());
      }
    return {low, high};
  }

  bool close(const double a, const double b, const double relative)
  {
    return std::abs(a - b) <= relative * std::abs(b);
  }
} // namespace

int main()
{
  test::HalfSpaceProblem           s(12, "sphere", Condition::normal_gap);
  dealii::LAPACKFullMatrix<double> lapack(s.grid.n_cells());
  lapack = s.body->influence().assemble_dense();
  lapack.compute_eigenvalues();
  double lambda_max = 0, lambda_min = 1e300;
  for (unsigned i = 0; i < s.grid.n_cells(); ++i)
    {
      lambda_max = std::max(lambda_max, lapack.eigenvalue(i).real());
      lambda_min = std::min(lambda_min, lapack.eigenvalue(i).real());
    }
  auto         primal = s.form(Algorithm::primal);
  const double limit  = stable_step_limit(*primal);
  std::cout << "primal: 2/lambda_max = " << 2 / lambda_max << ", estimate " << limit << std::endl;
  CHECK(limit <= 2 / lambda_max);
  CHECK(limit > 0.95 * 2 / lambda_max);

  // The dual form's linear part is the stiffness, [B]^{-1}: its largest
  // eigenvalue is 1 / lambda_min(B).
  auto         dual   = s.form(Algorithm::dual);
  const double lambda = largest_eigenvalue(*dual, 60);
  std::cout << "dual: 1/lambda_min(B) = " << 1 / lambda_min << ", estimate " << lambda << std::endl;
  CHECK(lambda <= 1.0001 / lambda_min);
  CHECK(lambda > 0.95 / lambda_min);

  // Lanczos on the whole grid: both ends of [B], and of [B]^{-1} for the dual.
  const std::vector<bool> all(s.grid.n_cells(), true);
  const auto              whole = extreme_eigenvalues(*primal, all, s.body->point_areas(), 80);
  std::cout << "Lanczos, whole grid: [" << whole.lambda_min << ", " << whole.lambda_max
            << "] in " << whole.steps << " steps; dense [" << lambda_min << ", " << lambda_max
            << "]" << std::endl;
  CHECK(close(whole.lambda_max, lambda_max, 1e-10));
  CHECK(close(whole.lambda_min, lambda_min, 1e-6));
  const auto inverse = extreme_eigenvalues(*dual, all, s.body->point_areas(), 80);
  CHECK(close(inverse.lambda_max, 1 / lambda_min, 1e-6));
  CHECK(close(inverse.lambda_min, 1 / lambda_max, 1e-10));

  // Restricted to the cells within r < 0.3: the submatrix [B]_cc.
  std::vector<bool>         disc(s.grid.n_cells());
  std::vector<unsigned int> inside;
  for (unsigned int k = 0; k < disc.size(); ++k)
    if ((disc[k] = s.grid.centre(k).norm() < 0.3))
      inside.push_back(k);
  const auto                 b = s.body->influence().assemble_dense();
  dealii::FullMatrix<double> b_cc(inside.size());
  for (unsigned int i = 0; i < inside.size(); ++i)
    for (unsigned int j = 0; j < inside.size(); ++j)
      b_cc(i, j) = b(inside[i], inside[j]);
  const auto [cc_min, cc_max] = dense_extremes(b_cc);
  const auto restricted       = extreme_eigenvalues(*primal, disc, s.body->point_areas(), 80);
  std::cout << "Lanczos, " << inside.size() << " cells of the disc: [" << restricted.lambda_min
            << ", " << restricted.lambda_max << "] in " << restricted.steps << " steps; dense ["
            << cc_min << ", " << cc_max << "]" << std::endl;
  // The disc has fewer than the steps: an invariant subspace, exact.
  CHECK(restricted.steps <= inside.size());
  CHECK(close(restricted.lambda_max, cc_max, 1e-10));
  CHECK(close(restricted.lambda_min, cc_min, 1e-10));
  CHECK(restricted.lambda_max < whole.lambda_max && restricted.lambda_min > whole.lambda_min);
  return test::finish();
}
