#include <dualcontact/contact/constraint.h>
#include <dualcontact/engine/fem/field_output.h>
#include <dualcontact/engine/fem/surface_operator.h>

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    ContactSurface<dim> checked_surface(const FemDiscretization<dim> &space,
                                        const BodyConstraints<dim>   &constraints,
                                        const EntryLocator           &locate)
    {
      ContactSurface<dim> surface(space, constraints.without_contact());
      if (surface.size() == 0)
        throw entry_error(locate, "Body/Model",
                          "the body has no free node on its contact boundary (boundary id " +
                            std::to_string(BoundaryId::contact) + " after import)");
      return surface;
    }
  } // namespace

  template <int dim>
  FemSurfaceOperator<dim>::FemSurfaceOperator(const FiniteElementParameters &parameters,
                                              const MeshContext &context, MPI_Comm comm,
                                              const double G, const double nu, TimerOutput &timer)
    : parameters(parameters)
    , shear_modulus(G)
    , poisson_ratio(nu)
    , timer(timer)
    , space(parameters, context, comm, G, nu)
    , constraints(space)
    , contact_surface(checked_surface(space, constraints, context.locate))
    , directions(contact_surface.normals())
  {
    surface_cells = std::make_unique<SurfaceCells<dim>>(space, constraints, contact_surface, directions);
  }

  template <int dim>
  void FemSurfaceOperator<dim>::restrict_contact_points(const std::vector<unsigned int> &keep,
                                                        const std::vector<bool>         &beyond_stamp)
  {
    std::vector<Tensor<1, 3>> kept;
    for (const unsigned k : keep)
      kept.push_back(directions[k]);
    directions = kept;
    contact_surface.restrict_to(keep, beyond_stamp);
    dual.reset(), primal.reset(), held.reset(), green.reset();
    if (space.simplex && space.fe.degree > 1)
      mass = std::make_unique<SurfaceMass<dim>>(space, contact_surface);
  }

  template <int dim>
  Vector<double> FemSurfaceOperator<dim>::pointwise_pressure(const Vector<double> &nodal) const
  {
    if (!mass)
      return SurfaceOperator::pointwise_pressure(nodal);
    Vector<double> forces(nodal);
    forces.scale(point_areas());
    return mass->pressure_from_forces(forces);
  }

  template <int dim>
  std::string FemSurfaceOperator<dim>::element_name() const
  {
    const std::string cells = space.simplex ? (dim == 3 ? "tetrahedra" : "triangles") :
                                              (dim == 3 ? "hexahedra" : "quadrilaterals");
    return (space.simplex ? "P" : "Q") + std::to_string(space.fe.degree) + " " + cells;
  }

  template <int dim>
  void FemSurfaceOperator<dim>::set_directions(const std::vector<Tensor<1, 3>> &d)
  {
    AssertDimension(d.size(), directions.size());
    double change = 0;
    for (unsigned k = 0; k < d.size(); ++k)
      change = std::max(change, (d[k] - directions[k]).norm());
    directions = d;
    // The dual and held systems' matrices carry the directions in their constraints.
    if (change > 0)
      dual.reset(), held.reset();
  }

  template <int dim>
  void FemSurfaceOperator<dim>::solve(ElasticSystem<dim> &system,
                                      const TrilinosWrappers::MPI::Vector &rhs,
                                      const double                         relative_tolerance)
  {
    // The tolerance is relative to the largest right-hand side of the run
    // (the load's scale), not to this one: the contact iteration's late
    // directions are small, and the error their image may carry is the
    // error an iterate's evaluation carries, not a fraction of their own
    // size (inexact Krylov methods relax the same way; doc/theory.md
    // section 8). A full-size solve keeps its relative tolerance.
    const double size = rhs.l2_norm();
    if (use == Use::evaluation)
      load_scale = std::max(load_scale, size);
    const double stopping = relative_tolerance > 0 ? relative_tolerance * size :
                                                     parameters.linear_tolerance * std::max(size, load_scale);
    system.solve(rhs, stopping, stats);
    last_solution.reinit(space.owned, space.relevant, space.comm);
    last_solution = system.solution();
  }

  template <int dim>
  void FemSurfaceOperator<dim>::stiffness(const SurfaceField &w_field, SurfaceField &p_field)
  {
    prescribe_displacement(w_field, p_field, 0.);
  }

  template <int dim>
  void FemSurfaceOperator<dim>::prescribe_displacement(const SurfaceField &w_field, SurfaceField &p_field,
                                                       const double relative_tolerance)
  {
    Timer clock;
    AssertThrow(w_field.n_components() == 1, ExcMessage("the FEM maps the normal component only"));
    const Vector<double> &w = w_field.values();
    if (!dual)
      {
        AffineConstraints<double> c;
        constraints.with_contact(c, contact_surface, directions, nullptr);
        dual = std::make_unique<ElasticSystem<dim>>(space, c, parameters, timer);
      }
    // Same lines, new values: the matrix and preconditioner stay.
    constraints.with_contact(dual->constraints, contact_surface, directions, &w);
    TrilinosWrappers::MPI::Vector rhs(space.owned, space.comm);
    surface_cells->add_prescribed_rhs(dual->constraints, rhs);
    solve(*dual, rhs, relative_tolerance);

    p_field.reinit(n_points(), 1);
    p_field.values() = normal_reactions();
    ++n_applications;
    application_seconds += clock.wall_time();
  }

  template <int dim>
  void FemSurfaceOperator<dim>::compliance(const SurfaceField &p, SurfaceField &w)
  {
    Timer              clock;
    const unsigned int n_components = p.n_components();
    AssertThrow(n_components == 1 || n_components == 3,
                ExcMessage("the FEM maps the normal component, or all three"));
    if (!primal)
      primal = std::make_unique<ElasticSystem<dim>>(space, constraints.without_contact(), parameters, timer);
    // Nodal forces A_k sum_j p_kj e_j over the contact frame (c_k, t1, t2):
    // the lumped surface mass, as the dual reads them. In plane strain t2 is
    // out of the plane and carries nothing.
    TrilinosWrappers::MPI::Vector        rhs(space.owned, space.comm);
    std::vector<types::global_dof_index> node_dofs(dim);
    Vector<double>                       force(dim);
    for (const unsigned k : contact_surface.owned_points())
      {
        const auto &node  = contact_surface.relevant_nodes().at(k);
        const auto  frame = contact_frame(directions[k]);
        for (unsigned d = 0; d < dim; ++d)
          {
            node_dofs[d] = node.dofs[d];
            force[d]     = 0;
            for (unsigned j = 0; j < n_components; ++j)
              force[d] += point_areas()[k] * p(k, j) * component_3d<dim>(frame[j], d);
          }
        // Through the constraints: a force on a symmetry-fixed component drops out.
        primal->constraints.distribute_local_to_global(force, node_dofs, rhs);
      }
    rhs.compress(VectorOperation::add);
    solve(*primal, rhs, 0.);
    surface_displacement(n_components, w);
    ++n_applications;
    application_seconds += clock.wall_time();
  }

  template <int dim>
  Vector<double> FemSurfaceOperator<dim>::normal_reactions() const
  {
    TrilinosWrappers::MPI::Vector reaction(space.owned, space.comm);
    surface_cells->reactions(last_solution, constraints.hanging_nodes(), reaction);
    Vector<double> mine(n_points());
    for (const unsigned k : contact_surface.owned_points())
      {
        const auto &node = contact_surface.relevant_nodes().at(k);
        double      r    = 0;
        for (unsigned d = 0; d < dim; ++d)
          r += reaction[node.dofs[d]] * component_3d<dim>(directions[k], d);
        mine[k] = r / point_areas()[k];
      }
    return contact_surface.gather(mine);
  }

  template <int dim>
  void FemSurfaceOperator<dim>::surface_displacement(const unsigned int n_components, SurfaceField &w) const
  {
    // In each node's contact frame, gathered component-wise.
    w.reinit(n_points(), n_components);
    std::vector<Vector<double>> mine(n_components, Vector<double>(n_points()));
    for (const unsigned k : contact_surface.owned_points())
      {
        const auto frame = contact_frame(directions[k]);
        for (unsigned j = 0; j < n_components; ++j)
          for (unsigned d = 0; d < dim; ++d)
            mine[j][k] += last_solution[contact_surface.relevant_nodes().at(k).dofs[d]] *
                          component_3d<dim>(frame[j], d);
      }
    for (unsigned j = 0; j < n_components; ++j)
      {
        const Vector<double> all = contact_surface.gather(mine[j]);
        for (unsigned k = 0; k < n_points(); ++k)
          w(k, j) = all[k];
      }
  }

  template <int dim>
  void FemSurfaceOperator<dim>::write_fields(const std::string &directory, const std::string &stem,
                                             const ContactPointFields  &fields,
                                             const ContactPointVectors &vectors) const
  {
    write_volume_fields(space, contact_surface, last_solution, fields, vectors, directory, stem);
  }

  template <int dim>
  bool FemSurfaceOperator<dim>::approximate_compliance(const SurfaceField &t, SurfaceField &u)
  {
    if (dim != 3 || t.n_components() != 1)
      return false;
    if (!green)
      make_green();
    u.reinit(t.n_points(), 1);
    green->apply(t.values(), u.values());
    return true;
  }

  template <int dim>
  void FemSurfaceOperator<dim>::make_green()
  {
    green = std::make_unique<HalfSpaceCompliance>(
      contact_surface.points(), contact_surface.areas(), contact_surface.owned_points(),
      parameters.symmetry, shear_modulus, poisson_ratio,
      [this](const Vector<double> &mine) { return contact_surface.gather(mine); });
    // The self terms fitted to the body (HalfSpaceCompliance::set_self_factor):
    // one stiffness solve of a pseudo-random field w, whose energy sits at
    // the element scale, and the factor that makes <t, G t> = <t, w>
    // (= <t, K^-1 t>) for t = K w, in the area-weighted product; kept
    // within [1, 10]. w hashes each node's position, not its index: the
    // nodes' order follows the dof numbering, which differs between rank
    // counts, and the fit (and so the iterations) must not.
    const unsigned int n = n_points();
    SurfaceField       w(n, 1), t(n, 1);
    for (unsigned int k = 0; k < n; ++k)
      {
        const Point<3> &x    = contact_surface.points()[k];
        const double    hash = std::sin(12.9898 * x[0] + 78.233 * x[1] + 37.719 * x[2]) * 43758.5453;
        w(k, 0)              = 2 * (hash - std::floor(hash)) - 1;
      }
    // Its field is of unit size, far above the load's, and the fit needs a
    // few digits only (a factor kept within [1, 10]).
    prescribe_displacement(w, t, 1e-4);
    Vector<double> off, whole;
    green->set_self_factor(0);
    green->apply(t.values(), off);
    green->set_self_factor(1);
    green->apply(t.values(), whole);
    double body = 0, far = 0, own = 0;
    for (unsigned int k = 0; k < n; ++k)
      {
        const double a = point_areas()[k] * t.values()[k];
        body += a * w.values()[k], far += a * off[k], own += a * (whole[k] - off[k]);
      }
    self_factor = own > 0 ? std::clamp((body - far) / own, 1., 10.) : 1.;
    green->set_self_factor(self_factor);
  }

  template class FemSurfaceOperator<2>;
  template class FemSurfaceOperator<3>;
} // namespace dualcontact
