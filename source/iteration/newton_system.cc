#include <dualcontact/iteration/newton_system.h>
#include <dualcontact/iteration/scheme.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace dualcontact
{
  NewtonSets NewtonSets::from_iterate(const SurfaceField &t, const SurfaceField &r, const double c,
                                      const FrictionBound &bound)
  {
    const unsigned int n = t.n_points();
    NewtonSets         sets;
    sets.bound = bound;
    sets.status.assign(n, PointStatus::separated);
    sets.direction.assign(n, {{0., 0.}});
    sets.rotation.assign(n, 0.);
    for (unsigned int k = 0; k < n; ++k)
      {
        const double y_normal = t(k, 0) - c * r(k, 0);
        if (!(y_normal < 0))
          continue;
        sets.status[k] = PointStatus::stick;
        if (t.n_components() < 3)
          continue;
        const double y1 = t(k, 1) - c * r(k, 1), y2 = t(k, 2) - c * r(k, 2);
        const double radius = bound.at(-y_normal), length = std::hypot(y1, y2);
        if (length <= radius)
          continue;
        // kappa < 1 here; where it is tiny (a disc of radius ~0), the slip
        // row holds the direction (m . t_T = 0) rather than dividing by it.
        const double kappa   = std::max(radius / length, 1e-12);
        sets.status[k]       = PointStatus::slip;
        sets.direction[k]    = {{y1 / length, y2 / length}};
        sets.rotation[k]     = (1 - kappa) / (kappa * c);
      }
    return sets;
  }

  NewtonSets NewtonSets::from_overlap(const Vector<double> &gap)
  {
    const std::vector<bool> in_contact = half_overlap_contact(gap);
    NewtonSets              sets;
    sets.status.assign(gap.size(), PointStatus::separated);
    sets.direction.assign(gap.size(), {{0., 0.}});
    sets.rotation.assign(gap.size(), 0.);
    for (unsigned int k = 0; k < gap.size(); ++k)
      if (in_contact[k])
        sets.status[k] = PointStatus::stick;
    return sets;
  }

  NewtonSystem::NewtonSystem(Formulation &form, NewtonSets sets, const double c)
    : form(form)
    , sets(std::move(sets))
    , c(c)
    , n(form.n_points())
    , n_components(form.n_components())
    , in_contact(n)
  {
    for (unsigned int k = 0; k < n; ++k)
      in_contact[k] = this->sets.status[k] != PointStatus::separated;
  }

  double NewtonSystem::tangent_m(const unsigned int k, const unsigned int j) const
  {
    return j == 1 ? -sets.direction[k][1] : sets.direction[k][0];
  }

  Vector<double> NewtonSystem::unknowns_of(const SurfaceField &t) const
  {
    Vector<double> z(t.values());
    for (unsigned int k = 0; k < n; ++k)
      if (sets.status[k] == PointStatus::separated)
        for (unsigned int j = 0; j < n_components; ++j)
          z[j * n + k] = 0;
      else if (sets.status[k] == PointStatus::slip)
        {
          z[n + k]     = tangent_m(k, 1) * t(k, 1) + tangent_m(k, 2) * t(k, 2);
          z[2 * n + k] = 0;
        }
    return z;
  }

  void NewtonSystem::expand(const Vector<double> &z, SurfaceField &t, const bool with_constant) const
  {
    const double f = sets.bound.slope, g = with_constant ? sets.bound.constant : 0.;
    t.reinit(n, n_components);
    for (unsigned int k = 0; k < n; ++k)
      if (sets.status[k] == PointStatus::stick)
        for (unsigned int j = 0; j < n_components; ++j)
          t(k, j) = z[j * n + k];
      else if (sets.status[k] == PointStatus::slip)
        {
          const double normal = z[k], across = z[n + k];
          t(k, 0)             = normal;
          for (unsigned int j = 1; j < 3; ++j)
            t(k, j) = (g - f * normal) * sets.direction[k][j - 1] + across * tangent_m(k, j);
        }
  }

  void NewtonSystem::rows(const SurfaceField &r, const Vector<double> &z, Vector<double> &out) const
  {
    out.reinit(n * n_components);
    for (unsigned int k = 0; k < n; ++k)
      switch (sets.status[k])
        {
          case PointStatus::separated: // t = 0
            for (unsigned int j = 0; j < n_components; ++j)
              out[j * n + k] = z[j * n + k];
            break;
          case PointStatus::stick:
            for (unsigned int j = 0; j < n_components; ++j)
              out[j * n + k] = r(k, j);
            break;
          case PointStatus::slip:
            out[k]         = r(k, 0);
            out[n + k]     = tangent_m(k, 1) * r(k, 1) + tangent_m(k, 2) * r(k, 2) +
                         sets.rotation[k] * z[n + k];
            out[2 * n + k] = z[2 * n + k];
            break;
        }
  }

  void NewtonSystem::apply(const Vector<double> &z, Vector<double> &out) const
  {
    SurfaceField t, u;
    expand(z, t, false);
    form.apply_residual_linear(t, u);
    rows(u, z, out);
  }

  SurfaceField NewtonSystem::field_of_rows(const Vector<double> &q) const
  {
    SurfaceField field(n, n_components);
    for (unsigned int k = 0; k < n; ++k)
      if (sets.status[k] == PointStatus::stick)
        for (unsigned int j = 0; j < n_components; ++j)
          field(k, j) = q[j * n + k];
      else if (sets.status[k] == PointStatus::slip)
        {
          field(k, 0) = q[k];
          for (unsigned int j = 1; j < 3; ++j)
            field(k, j) = q[n + k] * tangent_m(k, j);
        }
    return field;
  }

  void NewtonSystem::precondition(const Vector<double> &q, Vector<double> &z) const
  {
    SurfaceField traction;
    const bool   approximate = form.precondition_residual(field_of_rows(q), traction, in_contact);
    z                        = q; // the separated points' and slip points' idle rows
    for (unsigned int k = 0; k < n; ++k)
      {
        if (sets.status[k] == PointStatus::separated)
          continue;
        const unsigned int rows_here = sets.status[k] == PointStatus::slip ? 2 : n_components;
        for (unsigned int j = 0; j < rows_here; ++j)
          {
            double value = !approximate ? c * q[j * n + k] :
                           sets.status[k] == PointStatus::slip && j == 1 ?
                                          tangent_m(k, 1) * traction(k, 1) + tangent_m(k, 2) * traction(k, 2) :
                                          traction(k, j);
            // The slip row's own term adds to the compliance c^{-1} a point
            // has on itself.
            if (sets.status[k] == PointStatus::slip && j == 1)
              value /= 1 + sets.rotation[k] / c;
            z[j * n + k] = value;
          }
      }
  }

  namespace
  {
    struct SystemMatrix
    {
      const NewtonSystem &system;
      void vmult(Vector<double> &out, const Vector<double> &z) const { system.apply(z, out); }
    };
    struct SystemPreconditioner
    {
      const NewtonSystem &system;
      void vmult(Vector<double> &z, const Vector<double> &q) const { system.precondition(q, z); }
    };
  } // namespace

  void NewtonSystem::solve(SurfaceField &t, const SurfaceField &r, const double tolerance,
                           const bool relative)
  {
    // The iterate as the sets' unknowns, and its residual there: where t is
    // not of the sets' form (a point newly separated, a slip point off the
    // linearised direction) by linearity, one application more.
    const Vector<double> start = unknowns_of(t);
    SurfaceField         t_start, r_start(r);
    expand(start, t_start, true);
    SurfaceField moved(t_start);
    moved.values() -= t.values();
    if (moved.values().linfty_norm() > 0)
      {
        SurfaceField image;
        form.apply_residual_linear(moved, image);
        r_start.values() += image.values();
      }
    Vector<double> residual;
    rows(r_start, start, residual);
    residual *= -1.;

    Vector<double> scale;
    rows(form.state().displacement, Vector<double>(start.size()), scale);
    const double start_norm = residual.l2_norm();
    const double target     = tolerance * (relative || scale.l2_norm() == 0 ? start_norm : scale.l2_norm());
    Vector<double> step(start.size());
    if (start_norm > target)
      {
        dealii::SolverControl control(500, target, false, false);
        typename dealii::SolverGMRES<Vector<double>>::AdditionalData data(60, true);
        dealii::SolverGMRES<Vector<double>> gmres(control, data);
        try
          {
            gmres.solve(SystemMatrix{*this}, step, residual, SystemPreconditioner{*this});
          }
        catch (const dealii::SolverControl::NoConvergence &e)
          {
            if (!relative)
              throw LinearSolverFailure("the Newton step's GMRES did not converge in " +
                                        std::to_string(e.last_step) + " iterations (residual " +
                                        std::to_string(e.last_residual) + " of " +
                                        std::to_string(start_norm) + ")");
          }
      }
    step += start;
    expand(step, t, true);
  }
} // namespace dualcontact
