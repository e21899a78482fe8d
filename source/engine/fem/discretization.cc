#include <dualcontact/engine/fem/discretization.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>

namespace dualcontact
{
  namespace
  {
    template <int dim>
    std::unique_ptr<dealii::FiniteElement<dim>> lagrange_element(const bool simplex, const unsigned degree)
    {
      if (simplex)
        return std::make_unique<dealii::FE_SimplexP<dim>>(degree);
      return std::make_unique<dealii::FE_Q<dim>>(degree);
    }

    template <int dim>
    std::unique_ptr<const dealii::Mapping<dim>> geometry_mapping(const bool simplex, const unsigned degree)
    {
      // On simplices the mapping is itself a Lagrange element (MappingFE);
      // on hexahedra MappingQ, which follows the manifolds.
      if (simplex)
        return std::make_unique<dealii::MappingFE<dim>>(dealii::FE_SimplexP<dim>(degree));
      return std::make_unique<dealii::MappingQ<dim>>(degree);
    }
  } // namespace

  template <int dim>
  FemDiscretization<dim>::FemDiscretization(const FiniteElementParameters &parameters,
                                            const MeshContext &context, MPI_Comm communicator,
                                            const double G, const double nu)
    : comm(communicator)
    , tria(make_body_mesh<dim>(parameters, context, communicator))
    , simplex(tria->all_reference_cells_are_simplex())
    , fe(*lagrange_element<dim>(simplex, parameters.degree), dim)
    , mapping(geometry_mapping<dim>(simplex, parameters.shape->mapping_degree(parameters.degree)))
    , dof_handler(*tria)
    , shear_modulus(G)
    , poisson_ratio(nu)
    , mean_dilatation(parameters.mean_dilatation)
  {
    dof_handler.distribute_dofs(fe);
    owned = dof_handler.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
  }

  template <int dim>
  std::unique_ptr<dealii::FiniteElement<dim>> FemDiscretization<dim>::scalar_element() const
  {
    return lagrange_element<dim>(simplex, fe.degree);
  }

  template <int dim>
  bool FemDiscretization<dim>::rows_come_in_nodes() const
  {
    // FESystem numbers a support point's components together: the owned
    // row l holds component l mod dim wherever that layout holds.
    bool                                         blocked = owned.n_elements() % dim == 0;
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (blocked && cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (owned.is_element(dofs[i]) &&
                owned.index_within_set(dofs[i]) % dim != fe.system_to_component_index(i).first)
              blocked = false;
        }
    return dealii::Utilities::MPI::min(blocked ? 1 : 0, comm) == 1;
  }

  template <int dim>
  dealii::Quadrature<dim> FemDiscretization<dim>::cell_quadrature(const unsigned n) const
  {
    if (simplex)
      return dealii::QGaussSimplex<dim>(n);
    return dealii::QGauss<dim>(n);
  }

  template <int dim>
  dealii::Quadrature<dim - 1> FemDiscretization<dim>::face_quadrature(const unsigned n) const
  {
    if (simplex)
      return dealii::QGaussSimplex<dim - 1>(n);
    return dealii::QGauss<dim - 1>(n);
  }

  template struct FemDiscretization<2>;
  template struct FemDiscretization<3>;
} // namespace dualcontact
