#include <dualcontact/engine/fem/elasticity.h>
#include <dualcontact/engine/fem/field_output.h>
#include <dualcontact/output/files.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <list>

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

    /** The von Mises stress at each cell's centre. */
    template <int dim>
    Vector<float> cell_von_mises(const FemDiscretization<dim>        &space,
                                 const TrilinosWrappers::MPI::Vector &solution)
    {
      Vector<float>               von_mises(space.tria->n_active_cells());
      const Quadrature<dim>       midpoint = space.cell_quadrature(1);
      FEValues<dim>               fv(*space.mapping, space.fe, midpoint, update_gradients);
      std::vector<Tensor<2, dim>> grad(1);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad);
            const SymmetricTensor<2, dim> dev = deviator(stress(grad[0], space.shear_modulus, space.poisson_ratio));
            von_mises[cell->active_cell_index()] = std::sqrt(1.5 * (dev * dev));
          }
      return von_mises;
    }

    /**
     * Each cell's mean divergence of @p solution, by active cell index: the
     * volumetric strain a mean-dilatation (B-bar) body's stress is made of.
     */
    template <int dim>
    Vector<double> cell_mean_divergence(const FemDiscretization<dim>        &space,
                                        const TrilinosWrappers::MPI::Vector &solution)
    {
      Vector<double>        mean(space.tria->n_active_cells());
      const Quadrature<dim> quadrature = space.cell_quadrature(space.fe.degree + 1);
      FEValues<dim>         fv(*space.mapping, space.fe, quadrature, update_gradients | update_JxW_values);
      std::vector<double>   divergence(quadrature.size());
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_divergences(solution, divergence);
            double integral = 0, volume = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              integral += divergence[q] * fv.JxW(q), volume += fv.JxW(q);
            mean[cell->active_cell_index()] = integral / volume;
          }
      return mean;
    }

    /**
     * The stress tensor at every output point, from the displacement's
     * gradient there; on a mean-dilatation body with the cell's mean
     * divergence in its volumetric part, as the stiffness has it.
     */
    template <int dim>
    class StressTensor : public DataPostprocessorTensor<dim>
    {
    public:
      StressTensor(const FemDiscretization<dim> &space, const TrilinosWrappers::MPI::Vector &solution)
        : DataPostprocessorTensor<dim>("stress", update_gradients)
        , shear_modulus(space.shear_modulus)
        , poisson_ratio(space.poisson_ratio)
        , lambda(2 * shear_modulus * poisson_ratio / (1 - 2 * poisson_ratio))
      {
        if (space.mean_dilatation)
          mean_divergence = cell_mean_divergence(space, solution);
      }

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &input,
                                 std::vector<Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < input.solution_gradients.size(); ++q)
          {
            Tensor<2, dim> grad;
            for (unsigned int d = 0; d < dim; ++d)
              grad[d] = input.solution_gradients[q][d];
            SymmetricTensor<2, dim> s = stress(grad, shear_modulus, poisson_ratio);
            if (mean_divergence.size() > 0)
              s += lambda * (mean_divergence[input.template get_cell<dim>()->active_cell_index()] - trace(grad)) *
                   unit_symmetric_tensor<dim>();
            for (unsigned int d = 0; d < dim; ++d)
              for (unsigned int e = 0; e < dim; ++e)
                computed[q][Tensor<2, dim>::component_to_unrolled_index(TableIndices<2>(d, e))] = s[d][e];
          }
      }

    private:
      const double   shear_modulus, poisson_ratio, lambda;
      Vector<double> mean_divergence; ///< by active cell index; empty unless B-bar
    };

    /**
     * Each contact vector as a field of the displacement's layout: its
     * components at the S_c nodes' dofs (x1, x3 in plane strain), zero
     * elsewhere, ghosted for the output.
     */
    template <int dim>
    TrilinosWrappers::MPI::Vector as_nodal_vector(const FemDiscretization<dim>        &space,
                                                  const ContactSurface<dim>           &surface,
                                                  const TrilinosWrappers::MPI::Vector &layout,
                                                  const std::array<const Vector<double> *, 3> &xyz)
    {
      const IndexSet &owned = layout.locally_owned_elements();
      IndexSet        relevant;
      DoFTools::extract_locally_relevant_dofs(space.dof_handler, relevant);
      TrilinosWrappers::MPI::Vector values(owned, space.comm);
      for (const auto &[k, node] : surface.relevant_nodes())
        for (unsigned int d = 0; d < dim; ++d)
          if (owned.is_element(node.dofs[d]))
            values[node.dofs[d]] = (*xyz[dim == 3 ? d : (d == 0 ? 0 : 2)])[k];
      values.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector ghosted(owned, relevant, space.comm);
      ghosted = values;
      return ghosted;
    }
  } // namespace

  template <int dim>
  void write_volume_fields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                           const TrilinosWrappers::MPI::Vector &solution,
                           const ContactPointFields &fields, const ContactPointVectors &vectors,
                           const std::string &directory, const std::string &stem)
  {
    const ScalarContactFields<dim> contact(space, surface, fields);
    const Vector<float>            von_mises = cell_von_mises(space, solution);
    const StressTensor<dim>        stress_tensor(space, solution);
    std::list<TrilinosWrappers::MPI::Vector> nodal_vectors; // DataOut keeps references
    Vector<float>                    subdomain(space.tria->n_active_cells());
    subdomain = space.tria->locally_owned_subdomain();

    DataOut<dim> data_out;
    data_out.attach_dof_handler(space.dof_handler);
    std::vector<std::string> names(dim, "displacement");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(solution, names, DataOut<dim>::type_dof_data, kinds);
    data_out.add_data_vector(solution, stress_tensor);
    for (unsigned f = 0; f < fields.size(); ++f)
      data_out.add_data_vector(contact.dofs, contact.ghosted[f], fields[f].first);
    for (const auto &[name, xyz] : vectors)
      {
        nodal_vectors.push_back(as_nodal_vector(space, surface, solution, xyz));
        data_out.add_data_vector(nodal_vectors.back(), std::vector<std::string>(dim, name),
                                 DataOut<dim>::type_dof_data, kinds);
      }
    // Cell data: the stress of Q1 is discontinuous anyway.
    data_out.add_data_vector(von_mises, "von_mises");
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
                                       const ContactPointFields &, const ContactPointVectors &,
                                       const std::string &, const std::string &);
  template void write_volume_fields<3>(const FemDiscretization<3> &, const ContactSurface<3> &,
                                       const TrilinosWrappers::MPI::Vector &,
                                       const ContactPointFields &, const ContactPointVectors &,
                                       const std::string &, const std::string &);
} // namespace dualcontact
