#include <dualcontact/engine/fem/discretization.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>

namespace dualcontact
{
  template <int dim>
  FemDiscretization<dim>::FemDiscretization(const FiniteElementParameters &parameters,
                                            const MeshContext &context, MPI_Comm communicator,
                                            const double G, const double nu)
    : comm(communicator)
    , tria(make_body_mesh<dim>(parameters, context, communicator))
    , fe(dealii::FE_Q<dim>(parameters.degree), dim)
    , mapping(parameters.shape->mapping_degree(parameters.degree))
    , dof_handler(*tria)
    , shear_modulus(G)
    , poisson_ratio(nu)
  {
    dof_handler.distribute_dofs(fe);
    owned = dof_handler.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
  }

  template struct FemDiscretization<2>;
  template struct FemDiscretization<3>;
} // namespace dualcontact
