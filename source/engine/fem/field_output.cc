#include <dualcontact/engine/fem/elasticity.h>
#include <dualcontact/engine/fem/field_output.h>
#include <dualcontact/output/files.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /** The contact fields node by node on a scalar space of the same element and degree. */
    template <int dim>
    struct ScalarContactFields
    {
      ScalarContactFields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                          const ContactPointFields &fields)
        : fe(space.scalar_element())
        , dofs(*space.tria)
      {
        dofs.distribute_dofs(*fe);
        const IndexSet owned = dofs.locally_owned_dofs();
        IndexSet       relevant;
        DoFTools::extract_locally_relevant_dofs(dofs, relevant);
        std::map<types::global_dof_index, unsigned> point_of_first_dof;
        for (const auto &[k, node] : surface.relevant_nodes())
          point_of_first_dof[node.dofs[0]] = k;
        std::vector<TrilinosWrappers::MPI::Vector> owned_values(fields.size());
        for (auto &v : owned_values)
          v.reinit(owned, space.comm);
        std::vector<types::global_dof_index> vector_dofs(space.fe.n_dofs_per_cell()),
          scalar_dofs(fe->n_dofs_per_cell());
        for (const auto &cell : space.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(vector_dofs);
              typename DoFHandler<dim>::active_cell_iterator scalar_cell(&*space.tria, cell->level(),
                                                                         cell->index(), &dofs);
              scalar_cell->get_dof_indices(scalar_dofs);
              for (unsigned i = 0; i < vector_dofs.size(); ++i)
                {
                  const auto [c, base] = space.fe.system_to_component_index(i);
                  const auto it        = point_of_first_dof.find(vector_dofs[i]);
                  const auto s         = scalar_dofs[base];
                  if (c == 0 && it != point_of_first_dof.end() && owned.is_element(s))
                    for (unsigned f = 0; f < fields.size(); ++f)
                      owned_values[f][s] = (*fields[f].second)[it->second];
                }
            }
        ghosted.resize(fields.size());
        for (unsigned f = 0; f < fields.size(); ++f)
          {
            owned_values[f].compress(VectorOperation::insert);
            ghosted[f].reinit(owned, relevant, space.comm);
            ghosted[f] = owned_values[f];
          }
      }

      std::unique_ptr<FiniteElement<dim>>        fe;
      DoFHandler<dim>                            dofs;
      std::vector<TrilinosWrappers::MPI::Vector> ghosted; ///< one per field, in its order
    };

    /** The stress tensor's components, then the von Mises stress, at the cell centres. */
    template <int dim>
    std::vector<Vector<float>> cell_stresses(const FemDiscretization<dim>        &space,
                                             const TrilinosWrappers::MPI::Vector &solution)
    {
      const unsigned int          n_cells = space.tria->n_active_cells();
      std::vector<Vector<float>>  fields(dim * (dim + 1) / 2 + 1, Vector<float>(n_cells));
      const Quadrature<dim>       midpoint = space.cell_quadrature(1);
      FEValues<dim>               fv(*space.mapping, space.fe, midpoint, update_gradients);
      std::vector<Tensor<2, dim>> grad(1);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad);
            const SymmetricTensor<2, dim> s   = stress(grad[0], space.shear_modulus, space.poisson_ratio);
            const SymmetricTensor<2, dim> dev = deviator(s);
            const unsigned                c   = cell->active_cell_index();
            unsigned                      k   = 0;
            for (unsigned i = 0; i < dim; ++i)
              for (unsigned j = i; j < dim; ++j)
                fields[k++][c] = s[i][j];
            fields[k][c] = std::sqrt(1.5 * (dev * dev));
          }
      return fields;
    }
  } // namespace

  template <int dim>
  void write_volume_fields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                           const TrilinosWrappers::MPI::Vector &solution,
                           const ContactPointFields &fields, const std::string &directory,
                           const std::string &stem)
  {
    const ScalarContactFields<dim> contact(space, surface, fields);
    // Cell data: the stress of Q1 is discontinuous anyway.
    const std::vector<Vector<float>> stresses = cell_stresses(space, solution);
    Vector<float>                    subdomain(space.tria->n_active_cells());
    subdomain = space.tria->locally_owned_subdomain();

    DataOut<dim> data_out;
    data_out.attach_dof_handler(space.dof_handler);
    std::vector<std::string> names(dim, "displacement");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(solution, names, DataOut<dim>::type_dof_data, kinds);
    for (unsigned f = 0; f < fields.size(); ++f)
      data_out.add_data_vector(contact.dofs, contact.ghosted[f], fields[f].first);
    data_out.add_data_vector(stresses.back(), "von_mises");
    unsigned k = 0;
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j)
        data_out.add_data_vector(stresses[k++], "stress_" + std::to_string(i + 1) + std::to_string(j + 1));
    data_out.add_data_vector(subdomain, "subdomain");
    data_out.build_patches(*space.mapping, space.fe.degree);
    // Each rank its piece, rank 0 the record; each file whole or not at all.
    const unsigned    rank  = Utilities::MPI::this_mpi_process(space.comm);
    const std::string piece = stem + "." + std::to_string(rank) + ".vtu";
    write_file_atomically(directory + "/" + piece, [&](std::ostream &out) { data_out.write_vtu(out); });
    if (rank == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned r = 0; r < Utilities::MPI::n_mpi_processes(space.comm); ++r)
          pieces.push_back(stem + "." + std::to_string(r) + ".vtu");
        write_file_atomically(directory + "/" + stem + ".pvtu",
                              [&](std::ostream &out) { data_out.write_pvtu_record(out, pieces); });
      }
  }

  template void write_volume_fields<2>(const FemDiscretization<2> &, const ContactSurface<2> &,
                                       const TrilinosWrappers::MPI::Vector &,
                                       const ContactPointFields &, const std::string &, const std::string &);
  template void write_volume_fields<3>(const FemDiscretization<3> &, const ContactSurface<3> &,
                                       const TrilinosWrappers::MPI::Vector &,
                                       const ContactPointFields &, const std::string &, const std::string &);
} // namespace dualcontact
