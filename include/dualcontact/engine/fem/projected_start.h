#pragma once

/**
 * @file
 * @brief Starting guesses for a sequence of solves K x = b with one matrix
 * and changing right-hand sides (after Fischer, "Projection techniques for
 * iterative solution of Ax = b with successive right-hand sides", 1998).
 *
 * The contact iteration solves the same elastic system dozens of times, each
 * right-hand side close to a combination of earlier ones: the next iterate
 * is the last one plus a step along a direction whose image was just
 * solved for. The guess is the Galerkin projection of K^{-1} b onto the
 * span of the last solutions x_i, the best guess in the energy norm that CG
 * minimises: sum_i c_i x_i with G c = X^T b, G_ij = x_i^T K x_j. An iterate
 * that is such a combination (a step the bound did not cut) costs no CG
 * iteration, a new direction only the part of it the span misses.
 *
 * Fischer keeps the basis K-orthonormal and restarts it when full; the
 * contact iteration's last evaluation then lands just after a restart has
 * thrown away the iterate it is a step from. Here the last solutions are
 * kept as they are, the oldest dropped first, and the small system is
 * solved through G's eigenvectors, dropping the directions the span holds
 * twice (an uncut step makes x_{k+1} a combination of x_k and the image).
 */

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deque>
#include <functional>

namespace dualcontact
{
  class ProjectedStart
  {
  public:
    /** @brief Keep up to @p capacity solutions (a vector each). */
    explicit ProjectedStart(unsigned int capacity);

    /** @brief x <- the projection of K^{-1} b onto the kept span (zero when empty). */
    void guess(const dealii::TrilinosWrappers::MPI::Vector &b,
               dealii::TrilinosWrappers::MPI::Vector       &x) const;

    /** @brief Keep the solution @p x of K x = b (one product with K). */
    void add(const dealii::TrilinosWrappers::SparseMatrix &K,
             const dealii::TrilinosWrappers::MPI::Vector  &x);

    /**
     * @brief The matrix changed (the active-set step holds other nodes):
     * each kept solution passes through @p restrict (zeroing the newly
     * constrained dofs) and G is made again with the new @p K. The old
     * solutions stay a good span: the sets differ at a few nodes.
     */
    void refit(const dealii::TrilinosWrappers::SparseMatrix                         &K,
               const std::function<void(dealii::TrilinosWrappers::MPI::Vector &)> &restrict);

    unsigned int size() const { return solutions.size(); }

  private:
    unsigned int                                      capacity;
    std::deque<dealii::TrilinosWrappers::MPI::Vector> solutions; ///< x_i, newest last
    std::deque<std::deque<double>>                    gram; ///< x_i^T K x_j
  };
} // namespace dualcontact
