// The projected start (engine/fem/projected_start.h) on a 1D Laplacian,
// the SPD matrix of a string fixed at both ends: a right-hand side that is
// a combination of kept ones gets the combination of their solutions, a
// span that holds a solution twice (the uncut step: x_{k+1} in the span of
// x_k and a direction's image) still does, any guess is no worse than zero
// in the energy norm, and a full span drops its oldest solution first.

#include <dualcontact/engine/fem/projected_start.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include "../../check.h"

#include <cmath>

using namespace dualcontact;
using Matrix = dealii::TrilinosWrappers::SparseMatrix;
using Field    = dealii::TrilinosWrappers::MPI::Vector;

namespace
{
  const unsigned int n = 40;

  Matrix laplacian(const dealii::IndexSet &all)
  {
    dealii::DynamicSparsityPattern dsp(n, n);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = (i > 0 ? i - 1 : 0); j <= std::min(i + 1, n - 1); ++j)
        dsp.add(i, j);
    Matrix K;
    K.reinit(all, all, dsp, MPI_COMM_SELF);
    for (unsigned i = 0; i < n; ++i)
      {
        K.set(i, i, 2.);
        if (i > 0)
          K.set(i, i - 1, -1.);
        if (i + 1 < n)
          K.set(i, i + 1, -1.);
      }
    K.compress(dealii::VectorOperation::insert);
    return K;
  }

  /** The exact solution of K x = b of the string: b is K x for a chosen x. */
  Field field(const dealii::IndexSet &all, const double wave)
  {
    Field x(all, MPI_COMM_SELF);
    for (unsigned i = 0; i < n; ++i)
      x[i] = std::sin(wave * (i + 1)) + 0.1 * wave * i;
    x.compress(dealii::VectorOperation::insert);
    return x;
  }

  double energy_error(const Matrix &K, const Field &x, const Field &exact)
  {
    Field e(exact), Ke(exact);
    e -= x;
    K.vmult(Ke, e);
    return std::sqrt(e * Ke);
  }

  double distance(const Field &a, const Field &b)
  {
    Field d(a);
    d -= b;
    return d.l2_norm() / b.l2_norm();
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const dealii::IndexSet all = dealii::complete_index_set(n);
  const Matrix           K   = laplacian(all);
  auto                   rhs = [&](const Field &x) {
    Field b(x);
    K.vmult(b, x);
    return b;
  };

  ProjectedStart start(4);
  Field          guess(all, MPI_COMM_SELF);
  const Field    x1 = field(all, 0.3), x2 = field(all, 1.1), x3 = field(all, 2.0);
  // How far the guess for K x's right-hand side is from x, relative.
  auto miss = [&](const ProjectedStart &kept, const Field &x) {
    kept.guess(rhs(x), guess);
    return distance(guess, x);
  };

  // Empty: zero.
  start.guess(rhs(x1), guess);
  CHECK(guess.l2_norm() == 0);

  // A combination of the kept solutions is found exactly.
  start.add(K, x1);
  start.add(K, x2);
  Field combined(x1);
  combined.sadd(2., -3., x2);
  CHECK(miss(start, combined) < 1e-12);

  // The same solution twice, and a combination of the two (the uncut
  // step): the span is singular, the guess still exact.
  start.add(K, x2);
  start.add(K, combined);
  CHECK(start.size() == 4);
  CHECK(miss(start, combined) < 1e-10);

  // Anything else: the energy-norm best from the span, no worse than zero.
  start.guess(rhs(x3), guess);
  Field zero(all, MPI_COMM_SELF);
  CHECK(energy_error(K, guess, x3) <= energy_error(K, zero, x3));
  CHECK(energy_error(K, guess, x3) > 1e-6 * energy_error(K, zero, x3));

  // Full, the oldest go first: three more push out x1 and both copies of
  // x2, so x1 (in the span only through 2 x1 - 3 x2) is no longer there;
  // the newest are.
  const Field x4 = field(all, 0.7), x5 = field(all, 1.6);
  start.add(K, x3);
  start.add(K, x4);
  start.add(K, x5);
  CHECK(start.size() == 4);
  CHECK(miss(start, x5) < 1e-10);
  CHECK(miss(start, combined) < 1e-10);
  CHECK(miss(start, x1) > 1e-3);

  // Capacity 0 keeps nothing: every solve starts from zero.
  ProjectedStart none(0);
  none.add(K, x1);
  none.guess(rhs(x1), guess);
  CHECK(none.size() == 0 && guess.l2_norm() == 0);

  return test::finish();
}
