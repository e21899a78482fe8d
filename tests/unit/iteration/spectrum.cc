// The power-iteration step limit against the eigenvalues of the dense [B],
// for the primal form (compliance) and the dual one (its inverse).

#include <deal.II/lac/lapack_full_matrix.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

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
  return test::finish();
}
