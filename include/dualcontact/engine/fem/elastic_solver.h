#pragma once

/**
 * @file
 * @brief One linear elastic system K u = f under a fixed set of constrained
 * dofs: its matrix and preconditioner (ML AMG given the rigid-body modes, or
 * a direct factorization) are built once; only the constraint values and the
 * right-hand side change between solves, and each solve starts from the
 * projection of its answer onto the last solutions (ProjectedStart).
 */

#include <dualcontact/engine/fem/discretization.h>
#include <dualcontact/engine/fem/projected_start.h>

#include <deal.II/base/timer.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

class Epetra_MultiVector;

namespace dualcontact
{
  /** @brief Counters of the elastic solves (summary.json); their times are in the TimerOutput. */
  struct SolveStatistics
  {
    unsigned int n_solves                 = 0;
    unsigned int linear_iterations        = 0;
    double       first_solve_seconds      = 0; ///< the first solve, from zero: a cold solve
    unsigned int first_solve_iterations   = 0; ///< its CG iterations
  };

  template <int dim>
  class ElasticSystem
  {
  public:
    /** @brief Assemble under @p constraints (which fix the constrained dofs for good). */
    ElasticSystem(const FemDiscretization<dim> &space, const dealii::AffineConstraints<double> &constraints,
                  const FiniteElementParameters &parameters, dealii::TimerOutput &timer);
    ~ElasticSystem();

    /** @brief Same lines as at assembly, new values (the dual map's prescribed w). */
    dealii::AffineConstraints<double> constraints;

    /**
     * @brief solution() <- K^{-1} rhs, the constraints distributed; CG stops
     * at a residual of @p stopping_residual (the direct solver ignores it).
     * Throws LinearSolverFailure with a message that says what to change.
     */
    void solve(const dealii::TrilinosWrappers::MPI::Vector &rhs, double stopping_residual,
               SolveStatistics &statistics);

    /** @brief The last solution, owned entries. */
    const dealii::TrilinosWrappers::MPI::Vector &solution() const { return x; }

  private:
    const FemDiscretization<dim>                    &space;
    const FiniteElementParameters                   &parameters;
    dealii::TimerOutput                             &timer;
    dealii::TrilinosWrappers::SparseMatrix           matrix;
    dealii::TrilinosWrappers::PreconditionAMG        amg;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> direct;
    std::unique_ptr<Epetra_MultiVector>              null_space;
    dealii::TrilinosWrappers::MPI::Vector            x; ///< owned
    ProjectedStart                                   start;

    void assemble();
    void setup_amg();
    void run_solver(const dealii::TrilinosWrappers::MPI::Vector &rhs,
                    dealii::SolverControl                       &control);
  };
} // namespace dualcontact
