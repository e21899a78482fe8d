#include <dualcontact/engine/fem/elastic_solver.h>
#include <dualcontact/engine/fem/elasticity.h>
#include <dualcontact/engine/surface_operator.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /**
     * The rigid-body modes at the owned dofs, the null space the AMG needs:
     * the dim translations first, then the rotations unless @p translations_only
     * (then the support points are not needed, and not computed).
     */
    template <int dim>
    std::vector<std::vector<double>> rigid_body_modes(const FemDiscretization<dim> &space,
                                                      const bool translations_only)
    {
      std::map<types::global_dof_index, Point<dim>> support;
      if (!translations_only)
        DoFTools::map_dofs_to_support_points(*space.mapping, space.dof_handler, support);
      const unsigned int n_modes = translations_only ? dim : dim == 3 ? 6 : 3;
      std::vector<std::vector<double>> modes(n_modes, std::vector<double>(space.owned.n_elements()));
      std::vector<types::global_dof_index> dofs(space.fe.n_dofs_per_cell());
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              if (space.owned.is_element(dofs[i]))
                {
                  const unsigned    c = space.fe.system_to_component_index(i).first;
                  const unsigned    l = space.owned.index_within_set(dofs[i]);
                  modes[c][l]     = 1.;
                  if (translations_only)
                    continue;
                  const Point<dim> &x = support[dofs[i]];
                  if (dim == 2)
                    modes[2][l] = (c == 0 ? -x[1] : x[0]);
                  else
                    {
                      // rotations about x3, x1, x2
                      const double r[3][3] = {{-x[1], x[0], 0}, {0, -x[2], x[1]}, {x[2], 0, -x[0]}};
                      for (unsigned m = 0; m < 3; ++m)
                        modes[3 + m][l] = r[m][c];
                    }
                }
          }
      return modes;
    }

    /** Trilinos's own message from a deal.II exception, on one line. */
    std::string brief_message(const ExceptionBase &e)
    {
      std::string text = e.what();
      const auto  info = text.find("Additional information:");
      if (info != std::string::npos)
        text = text.substr(info + std::string("Additional information:").size());
      std::istringstream words(text);
      std::string        word, brief;
      while (words >> word && word.rfind("----", 0) != 0 && word != "Stacktrace:")
        brief += (brief.empty() ? "" : " ") + word;
      return brief;
    }
  } // namespace

  template <int dim>
  ElasticSystem<dim>::ElasticSystem(const FemDiscretization<dim>     &space,
                                    const AffineConstraints<double> &c,
                                    const FiniteElementParameters   &parameters,
                                    TimerOutput                     &timer,
                                    const AffineConstraints<double> *any_lines)
    : space(space)
    , parameters(parameters)
    , timer(timer)
    , start(parameters.start_vectors)
    , movable_lines(any_lines != nullptr)
  {
    TimerOutput::Scope scope(timer, "fem: matrices and preconditioners");
    constraints.copy_from(c);
    assemble(any_lines);
    if (parameters.linear_solver == LinearSolver::direct)
      {
        static SolverControl control;
        direct = std::make_unique<TrilinosWrappers::SolverDirect>(
          control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
        direct->initialize(matrix);
      }
    else
      setup_amg();
    x.reinit(space.owned, space.comm);
  }

  template <int dim>
  ElasticSystem<dim>::~ElasticSystem() = default;

  template <int dim>
  void ElasticSystem<dim>::assemble(const AffineConstraints<double> *any_lines)
  {
    // With movable lines the pattern is the one without them: a contact
    // line ties a node's components to each other, and every dof coupled
    // to one component of a node is coupled to all of them already.
    DynamicSparsityPattern dsp(space.relevant);
    DoFTools::make_sparsity_pattern(space.dof_handler, dsp, any_lines ? *any_lines : constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, space.owned, space.comm, space.relevant);
    matrix.reinit(space.owned, space.owned, dsp, space.comm);
    std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        cells.push_back(cell);
    add_cells(cells, constraints, 1.);
  }

  template <int dim>
  void ElasticSystem<dim>::add_cells(const std::vector<typename DoFHandler<dim>::active_cell_iterator> &cells,
                                     const AffineConstraints<double> &c, const double sign)
  {
    CellStiffness<dim> stiffness(*space.mapping, space.fe, space.cell_quadrature(space.fe.degree + 1),
                                 space.shear_modulus, space.poisson_ratio, space.mean_dilatation);
    std::vector<types::global_dof_index> dofs(space.fe.n_dofs_per_cell());
    FullMatrix<double>                   k;
    for (const auto &cell : cells)
      {
        k = stiffness.of(cell);
        k *= sign;
        cell->get_dof_indices(dofs);
        c.distribute_local_to_global(k, dofs, matrix);
        // deal.II puts |k_ii| on a constrained row's diagonal whatever the
        // sign: taking a cell out must take that out too.
        if (sign < 0)
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (c.is_constrained(dofs[i]))
              matrix.add(dofs[i], dofs[i], -2 * std::abs(k(i, i)));
      }
    matrix.compress(VectorOperation::add);
  }

  template <int dim>
  void ElasticSystem<dim>::change_constraints(const AffineConstraints<double> &new_constraints)
  {
    AssertThrow(movable_lines, ExcMessage("change_constraints() on a system with fixed lines"));
    TimerOutput::Scope scope(timer, "fem: matrices and preconditioners");
    const auto same_line = [&](const types::global_dof_index i) {
      if (constraints.is_constrained(i) != new_constraints.is_constrained(i))
        return false;
      return !constraints.is_constrained(i) ||
             *constraints.get_constraint_entries(i) == *new_constraints.get_constraint_entries(i);
    };
    // Only the cells with a dof whose line moved: the others add the same
    // entries under either set.
    std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
    std::vector<types::global_dof_index>                        dofs(space.fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          if (!std::all_of(dofs.begin(), dofs.end(), same_line))
            cells.push_back(cell);
        }
    add_cells(cells, constraints, -1.);
    add_cells(cells, new_constraints, 1.);
    constraints.copy_from(new_constraints);
    if (direct) // a factorization is of one matrix only
      direct->initialize(matrix);
    start.refit(matrix, [this](TrilinosWrappers::MPI::Vector &v) { constraints.set_zero(v); });
  }

  template <int dim>
  void ElasticSystem<dim>::setup_amg()
  {
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = space.fe.degree > 1;
    data.smoother_sweeps       = 2;
    data.aggregation_threshold = 0.02;
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused;
    data.set_parameters(list, unused, matrix);
    // deal.II 9.4 passes only constant modes; elasticity wants the
    // rotations too, so the null space is handed to ML directly (the
    // translations come first: 'translations' keeps those alone).
    const auto modes = rigid_body_modes(space, parameters.amg_modes == AmgModes::translations);
    null_space = std::make_unique<Epetra_MultiVector>(matrix.trilinos_matrix().RowMap(), modes.size());
    for (unsigned m = 0; m < modes.size(); ++m)
      for (unsigned l = 0; l < space.owned.n_elements(); ++l)
        (*null_space)[m][l] = modes[m][l];
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", int(modes.size()));
    list.set("null space: vectors", null_space->Values());
    // The AMG of few solves aggregates nodes rather than dofs: with the
    // translations that builds in less time and memory; with the rotations
    // it costs the many-solve schemes more iterations than it saves
    // (doc/theory.md section 9).
    if (parameters.amg_modes == AmgModes::translations && space.rows_come_in_nodes())
      list.set("PDE equations", dim);
    amg.initialize(matrix, list);
  }

  template <int dim>
  void ElasticSystem<dim>::run_solver(const TrilinosWrappers::MPI::Vector &rhs, SolverControl &control)
  {
    if (rhs.l2_norm() == 0)
      x = 0;
    else if (direct)
      direct->solve(x, rhs);
    else
      {
        start.guess(rhs, x);
        TrilinosWrappers::SolverCG cg(control);
        cg.solve(matrix, x, rhs, amg);
        // Before the constraints are distributed: the span holds solutions
        // of K x = b as CG sees it.
        start.add(matrix, x);
      }
  }

  template <int dim>
  void ElasticSystem<dim>::solve(const TrilinosWrappers::MPI::Vector &rhs, const double stopping_residual,
                                 SolveStatistics &stats)
  {
    TimerOutput::Scope scope(timer, "fem: elastic solves");
    Timer              clock;
    SolverControl      control(parameters.max_linear_iterations, std::max(stopping_residual, 1e-300));
    try
      {
        run_solver(rhs, control);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream message;
        message << std::setprecision(3) << "the elastic solve (CG with AMG) did not converge in "
                << e.last_step << " iterations: residual " << e.last_residual << " against "
                << control.tolerance()
                << " (raise Body/Finite element/Maximum linear iterations, or use "
                   "Linear solver = direct)";
        throw LinearSolverFailure(message.str());
      }
    catch (const ExceptionBase &e)
      {
        // Trilinos reports its own failures (AztecOO's loss of precision,
        // Amesos's singular matrix) as deal.II exceptions: the same stop.
        throw LinearSolverFailure("the elastic solve failed in Trilinos: " + brief_message(e) +
                                  " (a loss of precision means Body/Finite element/"
                                  "Linear solver tolerance asks for more than double "
                                  "precision holds)");
      }
    // A solve whose start already meets the tolerance runs no CG step, and
    // the control's count is then "invalid" (2^32 - 1): that is 0 steps,
    // not one less than a wrapped sum.
    const unsigned int steps =
      control.last_step() == numbers::invalid_unsigned_int ? 0 : control.last_step();
    constraints.distribute(x);
    if (stats.n_solves == 0)
      {
        stats.first_solve_seconds    = clock.wall_time();
        stats.first_solve_iterations = steps;
      }
    stats.linear_iterations += steps;
    ++stats.n_solves;
  }

  template class ElasticSystem<2>;
  template class ElasticSystem<3>;
} // namespace dualcontact
