#include <dualcontact/engine/halfspace/operator.h>

#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

#include <chrono>
#include <cmath>

namespace dualcontact
{
  HalfSpaceOperator::HalfSpaceOperator(const SurfaceGrid &grid, const SurfacePair &pair,
                                       const ContactConstraint &constraint,
                                       const unsigned int n_components, const bool use_fft,
                                       const FftPlanning planning, const unsigned int fft_threads,
                                       const bool periodic)
    : grid(grid)
    , n_field_components(n_components)
    , matrix(std::make_unique<InfluenceOperator>(
        grid, pair,
        constraint.normal_only && n_components == 1 ? InfluenceComponents::normal_only :
                                                      InfluenceComponents::all,
        use_fft, planning, fft_threads, periodic))
    , areas(grid.n_cells())
  {
    areas = grid.cell_area();
    set_directions(constraint.direction);
  }

  void HalfSpaceOperator::set_directions(const std::vector<Tensor<1, 3>> &d)
  {
    const unsigned int nc = matrix->n_components();
    // The normal block alone, every frame the same (a frictionless scene's
    // -e3): F^T B F is B itself, and no frame array is held.
    uniform_sign = 0;
    if (nc == 1 && n_field_components == 1 && !d.empty())
      {
        const double sign = contact_frame(d[0])[0][2];
        bool         same = std::abs(sign) == 1;
        for (unsigned int k = 1; same && k < d.size(); ++k)
          same = contact_frame(d[k])[0][2] == sign;
        if (same)
          {
            uniform_sign = sign;
            frame_axis.clear();
            return;
          }
      }
    frame_axis.assign(n_field_components * nc, Vector<double>(d.size()));
    for (unsigned int k = 0; k < d.size(); ++k)
      {
        const auto frame = contact_frame(d[k]);
        for (unsigned int j = 0; j < n_field_components; ++j)
          for (unsigned int c = 0; c < nc; ++c)
            frame_axis[j * nc + c][k] = frame[j][matrix->axis(c)];
      }
  }

  void HalfSpaceOperator::to_traction(const SurfaceField &t) const
  {
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    AssertThrow(t.n_components() <= n_field_components,
                dealii::ExcMessage("more traction components than the operator was made for"));
    traction.reinit(nc * n);
    if (uniform_sign != 0)
      {
        traction.add(uniform_sign, t.values());
        return;
      }
    for (unsigned int c = 0; c < nc; ++c)
      for (unsigned int j = 0; j < t.n_components(); ++j)
        {
          const Vector<double> &a = frame_axis[j * nc + c];
          for (unsigned int k = 0; k < n; ++k)
            traction[c * n + k] += a[k] * t(k, j);
        }
  }

  void HalfSpaceOperator::compliance(const SurfaceField &t, SurfaceField &u)
  {
    const auto         start = std::chrono::steady_clock::now();
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    u.reinit(n, t.n_components());
    if (uniform_sign != 0 && t.n_components() == 1)
      matrix->vmult(u.values(), t.values()); // (s e3)^T B (s e3) = B
    else
      {
        to_traction(t);
        matrix->vmult(response, traction);
      }
    for (unsigned int j = 0; uniform_sign == 0 && j < t.n_components(); ++j)
      for (unsigned int c = 0; c < nc; ++c)
        {
          const Vector<double> &a = frame_axis[j * nc + c];
          for (unsigned int k = 0; k < n; ++k)
            u(k, j) += a[k] * response[c * n + k];
        }
    ++n_applications;
    application_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  namespace
  {
    /** compliance() on flat vectors, the interface deal.II's solvers expect. */
    struct ComplianceMatrix
    {
      HalfSpaceOperator &op;
      unsigned int       n_components;
      void               vmult(Vector<double> &dst, const Vector<double> &src) const
      {
        SurfaceField t(op.n_points(), n_components), u;
        t.values() = src;
        op.compliance(t, u);
        dst = u.values();
      }
    };
  } // namespace

  void HalfSpaceOperator::stiffness(const SurfaceField &u, SurfaceField &t)
  {
    if (t.n_points() != u.n_points() || t.n_components() != u.n_components())
      t.reinit(u.n_points(), u.n_components());
    const double norm = u.values().l2_norm();
    if (norm == 0)
      {
        t.values() = 0;
        return;
      }
    dealii::SolverControl            control(10 * u.values().size() + 100, 1e-11 * norm);
    dealii::SolverCG<Vector<double>> cg(control);
    try
      {
        cg.solve(ComplianceMatrix{*this, u.n_components()}, t.values(), u.values(),
                 dealii::PreconditionIdentity());
      }
    catch (const std::exception &)
      {
        throw LinearSolverFailure("the conjugate-gradient solve with the influence matrix did not "
                                  "converge in " + std::to_string(control.last_step()) +
                                  " iterations (residual " + std::to_string(control.last_value()) + ")");
      }
    cg_iterations += control.last_step();
  }

  bool HalfSpaceOperator::approximate_stiffness(const SurfaceField &u, SurfaceField &t)
  {
    // The influence operator's area-free cell tractions are the field's
    // values: the inverse acts on them directly (frames off the vertical
    // only make it a little less close). A tangential component takes the
    // normal block's inverse scaled by the ratio of a cell's own normal and
    // tangential compliances: Cerruti's kernel is Boussinesq's within
    // (1 - nu) at every wavelength, and the coupling blocks, (1 - 2 nu)
    // smaller, are left out.
    t.reinit(u.n_points(), u.n_components());
    if (u.n_components() == 1) // the normal block alone: no copies of the field
      {
        matrix->apply_normal_inverse(t.values(), u.values());
        return true;
      }
    Vector<double> block;
    for (unsigned int j = 0; j < u.n_components(); ++j)
      {
        matrix->apply_normal_inverse(block, u.component(j));
        const double scale = j == 0 ? 1. : normal_to_tangential_ratio();
        for (unsigned int k = 0; k < u.n_points(); ++k)
          t(k, j) = scale * block[k];
      }
    return true;
  }

  double HalfSpaceOperator::normal_to_tangential_ratio()
  {
    if (tangential_ratio > 0)
      return tangential_ratio;
    const unsigned int centre = grid.n_cells() / 2;
    double             own[2];
    for (unsigned int j = 0; j < 2; ++j)
      {
        SurfaceField unit(grid.n_cells(), j + 1), u;
        unit(centre, j) = 1;
        compliance(unit, u);
        --n_applications;
        own[j] = u(centre, j);
      }
    tangential_ratio = own[1] > 0 ? own[0] / own[1] : 1.;
    return tangential_ratio;
  }

  bool HalfSpaceOperator::approximate_compliance(const SurfaceField &t, SurfaceField &u)
  {
    compliance(t, u);
    return true;
  }

  std::array<Vector<double>, 3> HalfSpaceOperator::displacement(const SurfaceField &t) const
  {
    const unsigned int n = grid.n_cells(), nc = matrix->n_components();
    std::array<Vector<double>, 3> u;
    if (uniform_sign != 0 && t.n_components() == 1)
      {
        matrix->vmult(u[2], t.values());
        u[2] *= uniform_sign; // the traction s t along z
        return u;
      }
    to_traction(t);
    matrix->vmult(response, traction);
    for (unsigned int c = 0; c < nc; ++c)
      {
        u[matrix->axis(c)].reinit(n);
        for (unsigned int k = 0; k < n; ++k)
          u[matrix->axis(c)][k] = response[c * n + k];
      }
    return u;
  }
} // namespace dualcontact
