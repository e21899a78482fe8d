#include <dualcontact/engine/fem/surface_operator.h>

#include <deal.II/base/timer.h>

namespace dualcontact
{
  using namespace dealii;

  template <int dim>
  void FemSurfaceOperator<dim>::solve_with_contact_set(const std::vector<bool> &held_points,
                                                       const Vector<double> &gap, SurfaceField &p,
                                                       SurfaceField &w, const double relative_tolerance)
  {
    Timer          clock;
    Vector<double> values(gap);
    for (unsigned int k = 0; k < n_points(); ++k)
      values[k] = held_points[k] ? gap[k] : 0.;
    AffineConstraints<double> c;
    constraints.with_contact(c, contact_surface, directions, &values, &held_points);
    if (!held)
      held = std::make_unique<ElasticSystem<dim>>(space, c, parameters, timer, &constraints.without_contact());
    else if (held_points != held_nodes)
      held->change_constraints(c);
    else
      held->constraints.copy_from(c); // same lines, new values (a new depth)
    held_nodes = held_points;
    TrilinosWrappers::MPI::Vector rhs(space.owned, space.comm);
    surface_cells->add_prescribed_rhs(held->constraints, rhs);
    solve(*held, rhs, relative_tolerance);
    // The pressure where the stamp holds; elsewhere it is zero by the
    // problem's statement, and what the reaction shows there is the solve's error.
    p.reinit(n_points(), 1);
    p.values() = normal_reactions();
    for (unsigned int k = 0; k < n_points(); ++k)
      if (!held_points[k])
        p(k, 0) = 0;
    surface_displacement(1, w);
    ++n_applications;
    application_seconds += clock.wall_time();
  }

  template class FemSurfaceOperator<2>;
  template class FemSurfaceOperator<3>;
} // namespace dualcontact
