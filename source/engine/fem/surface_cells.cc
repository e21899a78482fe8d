#include <dualcontact/engine/fem/elasticity.h>
#include <dualcontact/engine/fem/surface_cells.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <set>

namespace dualcontact
{
  using namespace dealii;

  template <int dim>
  SurfaceCells<dim>::SurfaceCells(const FemDiscretization<dim>    &space,
                                  const BodyConstraints<dim>      &constraints,
                                  const ContactSurface<dim>       &surface,
                                  const std::vector<Tensor<1, 3>> &directions)
    : space(space)
  {
    std::set<types::global_dof_index> surface_dofs;
    {
      AffineConstraints<double> probe;
      Vector<double>            ones(surface.size());
      ones = 1.;
      constraints.with_contact(probe, surface, directions, &ones);
      for (const auto i : space.relevant)
        if (probe.is_inhomogeneously_constrained(i))
          surface_dofs.insert(i);
    }
    const auto                          &fe = space.fe;
    std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              cell->face(f)->get_dof_indices(face_dofs);
              surface_dofs.insert(face_dofs.begin(), face_dofs.end());
            }
    CellStiffness<dim> stiffness(*space.mapping, fe, space.cell_quadrature(fe.degree + 1),
                                 space.shear_modulus, space.poisson_ratio, space.mean_dilatation);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          if (std::none_of(dofs.begin(), dofs.end(), [&](auto d) { return surface_dofs.count(d) > 0; }))
            continue;
          cells.push_back(cell);
          matrices.push_back(stiffness.of(cell));
        }
  }

  template <int dim>
  void SurfaceCells<dim>::add_prescribed_rhs(const AffineConstraints<double> &constraints,
                                             TrilinosWrappers::MPI::Vector   &rhs) const
  {
    std::vector<types::global_dof_index> dofs(space.fe.n_dofs_per_cell());
    Vector<double>                       zero(space.fe.n_dofs_per_cell());
    for (unsigned i = 0; i < cells.size(); ++i)
      {
        cells[i]->get_dof_indices(dofs);
        constraints.distribute_local_to_global(zero, dofs, rhs, matrices[i]);
      }
    rhs.compress(VectorOperation::add);
  }

  template <int dim>
  void SurfaceCells<dim>::reactions(const TrilinosWrappers::MPI::Vector &solution,
                                    const AffineConstraints<double>     &hanging,
                                    TrilinosWrappers::MPI::Vector       &reaction) const
  {
    std::vector<types::global_dof_index> dofs(space.fe.n_dofs_per_cell());
    Vector<double> local(space.fe.n_dofs_per_cell()), force(space.fe.n_dofs_per_cell());
    for (unsigned i = 0; i < cells.size(); ++i)
      {
        cells[i]->get_dof_indices(dofs);
        for (unsigned j = 0; j < dofs.size(); ++j)
          local[j] = solution[dofs[j]];
        matrices[i].vmult(force, local);
        reaction.add(dofs, force);
      }
    reaction.compress(VectorOperation::add);
    // A hanging node has no equation of its own: its share of the reaction
    // belongs to the nodes it hangs from (the reaction of the constrained system).
    std::vector<types::global_dof_index> masters;
    std::vector<double>                  shares;
    for (const auto i : space.owned)
      if (const auto *entries = hanging.get_constraint_entries(i))
        for (const auto &[j, weight] : *entries)
          masters.push_back(j), shares.push_back(weight * reaction[i]);
    TrilinosWrappers::MPI::Vector moved(space.owned, space.comm);
    moved.add(masters, shares);
    moved.compress(VectorOperation::add);
    reaction += moved;
  }

  template class SurfaceCells<2>;
  template class SurfaceCells<3>;
} // namespace dualcontact
