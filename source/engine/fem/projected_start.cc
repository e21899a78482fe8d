#include <dualcontact/engine/fem/projected_start.h>

#include <deal.II/lac/lapack_full_matrix.h>

namespace dualcontact
{
  ProjectedStart::ProjectedStart(const unsigned int capacity)
    : capacity(capacity)
  {}

  void ProjectedStart::guess(const dealii::TrilinosWrappers::MPI::Vector &b,
                             dealii::TrilinosWrappers::MPI::Vector       &x) const
  {
    x                = 0;
    const unsigned n = solutions.size();
    if (n == 0)
      return;
    // G c = X^T b through G's eigenvectors, leaving out those of
    // eigenvalues below 1e-10 of the largest: what G holds of them is
    // round-off. G and X^T b are global sums, so every rank finds the
    // same c.
    dealii::LAPACKFullMatrix<double> G(n, n);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j)
        G(i, j) = gram[i][j];
    dealii::Vector<double> projections(n), c(n);
    for (unsigned i = 0; i < n; ++i)
      projections[i] = solutions[i] * b;
    dealii::Vector<double>     values;
    dealii::FullMatrix<double> vectors;
    G.compute_eigenvalues_symmetric(-1e300, 1e300, 0., values, vectors);
    const double largest = values.linfty_norm();
    for (unsigned m = 0; m < values.size(); ++m)
      if (values[m] > 1e-10 * largest)
        {
          double along = 0;
          for (unsigned i = 0; i < n; ++i)
            along += vectors(i, m) * projections[i];
          for (unsigned i = 0; i < n; ++i)
            c[i] += vectors(i, m) * along / values[m];
        }
    for (unsigned i = 0; i < n; ++i)
      x.add(c[i], solutions[i]);
  }

  void ProjectedStart::refit(const dealii::TrilinosWrappers::SparseMatrix &K,
                             const std::function<void(dealii::TrilinosWrappers::MPI::Vector &)> &restrict)
  {
    std::deque<dealii::TrilinosWrappers::MPI::Vector> kept;
    kept.swap(solutions);
    gram.clear();
    for (auto &x : kept)
      {
        restrict(x);
        add(K, x);
      }
  }

  void ProjectedStart::add(const dealii::TrilinosWrappers::SparseMatrix &K,
                           const dealii::TrilinosWrappers::MPI::Vector  &x)
  {
    if (capacity == 0)
      return;
    if (solutions.size() == capacity)
      {
        solutions.pop_front(), gram.pop_front();
        for (auto &row : gram)
          row.pop_front();
      }
    dealii::TrilinosWrappers::MPI::Vector Kx(x);
    K.vmult(Kx, x);
    for (unsigned i = 0; i < solutions.size(); ++i)
      gram[i].push_back(solutions[i] * Kx);
    gram.emplace_back();
    for (unsigned i = 0; i < solutions.size(); ++i)
      gram.back().push_back(gram[i].back());
    gram.back().push_back(x * Kx);
    solutions.push_back(x);
  }
} // namespace dualcontact
