#include <dualcontact/halfspace_operator.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/precondition.h>

#include <chrono>

namespace dualcontact
{
  HalfSpaceOperator::HalfSpaceOperator(const SurfaceGrid &grid,
                                       const double       shear_modulus,
                                       const double       poisson_ratio,
                                       const ContactConstraint &constraint,
                                       const bool         use_fft)
    : grid(grid)
    , matrix(std::make_unique<InfluenceOperator>(
        grid, shear_modulus, poisson_ratio,
        constraint.normal_only ? InfluenceComponents::normal_only : InfluenceComponents::all,
        use_fft))
    , directions(constraint.direction)
    , areas(grid.n_cells())
  {
    areas = grid.cell_area();
  }

  void HalfSpaceOperator::set_directions(const std::vector<Tensor<1, 3>> &d)
  {
    directions = d;
  }

  void HalfSpaceOperator::to_traction(const Vector<double> &p) const
  {
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    traction.reinit(nc * n);
    for (unsigned int c = 0; c < nc; ++c)
      for (unsigned int k = 0; k < n; ++k)
        traction[c * n + k] = directions[k][matrix->axis(c)] * p[k];
  }

  void HalfSpaceOperator::compliance(const Vector<double> &p, Vector<double> &w)
  {
    const auto start = std::chrono::steady_clock::now();
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    to_traction(p);
    matrix->vmult(response, traction);
    w.reinit(n);
    for (unsigned int c = 0; c < nc; ++c)
      for (unsigned int k = 0; k < n; ++k)
        w[k] += directions[k][matrix->axis(c)] * response[c * n + k];
    ++n_applications;
    application_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  namespace
  {
    /** compliance() with the interface deal.II's solvers expect. */
    struct ComplianceMatrix
    {
      HalfSpaceOperator &op;
      void vmult(Vector<double> &dst, const Vector<double> &src) const
      {
        op.compliance(src, dst);
      }
    };
  } // namespace

  void HalfSpaceOperator::stiffness(const Vector<double> &w, Vector<double> &p)
  {
    if (p.size() != w.size())
      p.reinit(w.size());
    const double norm = w.l2_norm();
    if (norm == 0)
      {
        p = 0;
        return;
      }
    dealii::SolverControl control(10 * w.size() + 100, 1e-11 * norm);
    dealii::SolverCG<Vector<double>> cg(control);
    try
      {
        cg.solve(ComplianceMatrix{*this}, p, w, dealii::PreconditionIdentity());
      }
    catch (const std::exception &)
      {
        throw LinearSolverFailure(
          "the conjugate-gradient solve with the influence matrix did not "
          "converge in " + std::to_string(control.last_step()) +
          " iterations (residual " + std::to_string(control.last_value()) + ")");
      }
    cg_iterations += control.last_step();
  }

  std::array<Vector<double>, 3>
  HalfSpaceOperator::displacement(const Vector<double> &p) const
  {
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    to_traction(p);
    matrix->vmult(response, traction);
    std::array<Vector<double>, 3> u;
    for (auto &component : u)
      component.reinit(n);
    for (unsigned int c = 0; c < nc; ++c)
      for (unsigned int k = 0; k < n; ++k)
        u[matrix->axis(c)][k] = response[c * n + k];
    return u;
  }
} // namespace dualcontact
