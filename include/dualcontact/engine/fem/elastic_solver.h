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
    /**
     * @brief Assemble under @p constraints (which fix the constrained dofs
     * for good, unless @p any_lines is given: then the matrix's pattern is
     * that of those constraints with the constrained entries kept, which
     * holds the entries of any set of contact lines added to them, and
     * change_constraints() may move the lines).
     */
    ElasticSystem(const FemDiscretization<dim> &space, const dealii::AffineConstraints<double> &constraints,
                  const FiniteElementParameters &parameters, dealii::TimerOutput &timer,
                  const dealii::AffineConstraints<double> *any_lines = nullptr);
    ~ElasticSystem();

    /** @brief Same lines as at assembly, new values (the dual map's prescribed w). */
    dealii::AffineConstraints<double> constraints;

    /**
     * @brief New lines (the active-set step's new contact set): the cells
     * with a dof whose line changed are assembled again, the AMG is kept (a
     * preconditioner of the old matrix, close to the new one; a direct
     * solver factorizes again), and the projected start refits its span to
     * the new matrix. Only on a system made with @p any_lines.
     */
    void change_constraints(const dealii::AffineConstraints<double> &new_constraints);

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

    const bool                                       movable_lines;

    void assemble(const dealii::AffineConstraints<double> *any_lines);
    /** @brief matrix += sign * the cells' element matrices through @p c (sign -1 takes them out). */
    void add_cells(const std::vector<typename dealii::DoFHandler<dim>::active_cell_iterator> &cells,
                   const dealii::AffineConstraints<double> &c, double sign);
    void setup_amg();
    void run_solver(const dealii::TrilinosWrappers::MPI::Vector &rhs,
                    dealii::SolverControl                       &control);
  };
} // namespace dualcontact
