#include <dualcontact/engine/fem/surface_mass.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  using namespace dealii;

  template <int dim>
  SurfaceMass<dim>::SurfaceMass(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface)
  {
    std::map<types::global_dof_index, unsigned int> point_of;
    for (const auto &[k, node] : surface.relevant_nodes())
      point_of[node.dofs[0]] = k;
    // (row, column, value) from the contact faces of the owned cells.
    const auto               &fe         = space.fe;
    const Quadrature<dim - 1> quadrature = space.face_quadrature(fe.degree + 1);
    FEFaceValues<dim>         fv(*space.mapping, fe, quadrature, update_values | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<double>                  entries;
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              fv.reinit(cell, f);
              cell->get_dof_indices(dofs);
              for (unsigned i = 0; i < dofs.size(); ++i)
                for (unsigned j = 0; j < dofs.size(); ++j)
                  {
                    const auto a = point_of.find(dofs[i]), b = point_of.find(dofs[j]);
                    if (a == point_of.end() || b == point_of.end())
                      continue;
                    double m = 0;
                    for (unsigned q = 0; q < quadrature.size(); ++q)
                      m += fv.shape_value_component(i, q, 0) * fv.shape_value_component(j, q, 0) *
                           fv.JxW(q);
                    entries.insert(entries.end(), {double(a->second), double(b->second), m});
                  }
            }
    const auto             parts = Utilities::MPI::all_gather(space.comm, entries);
    DynamicSparsityPattern dsp(surface.size(), surface.size());
    for (const auto &part : parts)
      for (std::size_t i = 0; i + 3 <= part.size(); i += 3)
        dsp.add(unsigned(part[i]), unsigned(part[i + 1]));
    // A point no kept face touches (none should) keeps its lumped area.
    for (unsigned k = 0; k < surface.size(); ++k)
      dsp.add(k, k);
    pattern.copy_from(dsp);
    matrix.reinit(pattern);
    for (const auto &part : parts)
      for (std::size_t i = 0; i + 3 <= part.size(); i += 3)
        matrix.add(unsigned(part[i]), unsigned(part[i + 1]), part[i + 2]);
    for (unsigned k = 0; k < surface.size(); ++k)
      if (matrix.diag_element(k) == 0)
        matrix.set(k, k, surface.areas()[k]);
    solver.initialize(matrix);
  }

  template <int dim>
  Vector<double> SurfaceMass<dim>::pressure_from_forces(const Vector<double> &forces) const
  {
    Vector<double> p(forces);
    solver.solve(p);
    double scale = 0;
    bool   admissible = true;
    for (const double v : p)
      scale = std::max(scale, std::abs(v)), admissible &= v <= 0;
    if (admissible)
      return p;
    // Near a singular edge (a flat punch's rim) the consistent field
    // overshoots into tension. The non-tensile field closest in L2(S_c)
    // minimizes p.M p / 2 - p.f under p <= 0: projected Gauss-Seidel, which
    // converges for any symmetric positive definite M, and fast for a mass
    // matrix (its condition number does not grow with refinement).
    for (auto &v : p)
      v = std::min(v, 0.);
    for (unsigned int sweep = 0; sweep < 10000; ++sweep)
      {
        double change = 0;
        for (unsigned int i = 0; i < p.size(); ++i)
          {
            double r = forces[i];
            for (auto e = matrix.begin(i); e != matrix.end(i); ++e)
              if (e->column() != i)
                r -= e->value() * p[e->column()];
            const double next = std::min(r / matrix.diag_element(i), 0.);
            change            = std::max(change, std::abs(next - p[i]));
            p[i]              = next;
          }
        if (change <= 1e-13 * scale)
          break;
      }
    return p;
  }

  template class SurfaceMass<2>;
  template class SurfaceMass<3>;
} // namespace dualcontact
