#include <dualcontact/engine/fem/constraints.h>

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools.h>

namespace dualcontact
{
  using namespace dealii;

  template <int dim>
  BodyConstraints<dim>::BodyConstraints(const FemDiscretization<dim> &space)
    : space(space)
  {
    make(base, nullptr, nullptr, nullptr, nullptr);
    hanging.reinit(space.relevant);
    DoFTools::make_hanging_node_constraints(space.dof_handler, hanging);
    hanging.close();
  }

  template <int dim>
  void BodyConstraints<dim>::with_contact(AffineConstraints<double> &c,
                                          const ContactSurface<dim> &surface,
                                          const std::vector<Tensor<1, 3>> &directions,
                                          const Vector<double>            *w,
                                          const std::vector<bool>         *held) const
  {
    make(c, &surface, &directions, w, held);
  }

  template <int dim>
  void BodyConstraints<dim>::make(AffineConstraints<double> &c, const ContactSurface<dim> *surface,
                                  const std::vector<Tensor<1, 3>> *directions,
                                  const Vector<double>            *w,
                                  const std::vector<bool>         *held) const
  {
    c.clear();
    c.reinit(space.relevant);
    if (surface)
      // c_k . u = w_k, solved for the node's chosen component:
      // u_m = sum_{j != m} (-c_j / c_m) u_j + w_k / c_m.
      for (const auto &[k, node] : surface->relevant_nodes())
        {
          if (held && !(*held)[k])
            continue; // free of traction: no line
          const unsigned m  = node.component;
          const double   cm = component_3d<dim>((*directions)[k], m);
          // The engine refuses such directions first (with the node's place).
          Assert(std::abs(cm) >= 0.2, ExcMessage("contact direction nearly tangential to the body"));
          c.add_line(node.dofs[m]);
          for (unsigned j = 0; j < dim; ++j)
            if (j != m)
              c.add_entry(node.dofs[m], node.dofs[j], -component_3d<dim>((*directions)[k], j) / cm);
          c.set_inhomogeneity(node.dofs[m], w ? (*w)[k] / cm : 0.);
        }
    DoFTools::make_hanging_node_constraints(space.dof_handler, c);
    VectorTools::interpolate_boundary_values(*space.mapping, space.dof_handler, BoundaryId::fixed,
                                             Functions::ZeroFunction<dim>(dim), c);
    for (const unsigned id : {BoundaryId::symmetry_x, BoundaryId::symmetry_y})
      {
        ComponentMask mask(dim, false);
        mask.set(id == BoundaryId::symmetry_x ? 0 : 1, true);
        VectorTools::interpolate_boundary_values(*space.mapping, space.dof_handler, id,
                                                 Functions::ZeroFunction<dim>(dim), c, mask);
      }
    {
      ComponentMask in_plane(dim, true);
      in_plane.set(dim - 1, false); // the normal to the contact plane, x3, is free
      VectorTools::interpolate_boundary_values(*space.mapping, space.dof_handler,
                                               BoundaryId::side_in_plane,
                                               Functions::ZeroFunction<dim>(dim), c, in_plane);
    }
    c.close();
  }

  template class BodyConstraints<2>;
  template class BodyConstraints<3>;
} // namespace dualcontact
