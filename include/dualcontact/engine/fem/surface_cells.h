#pragma once

/**
 * @file
 * @brief The owned cells that touch S_c and their element matrices: what the
 * dual map needs to assemble the right-hand side of a prescribed surface
 * displacement and to read the consistent reaction forces r = K u there.
 */

#include <dualcontact/engine/fem/constraints.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace dualcontact
{
  template <int dim>
  class SurfaceCells
  {
  public:
    /**
     * @brief Every cell with a dof on a contact face, or a dof whose constraint
     * inherits a contact value (hanging nodes on S_c, and hanging nodes below
     * it whose masters lie on S_c: the centre of a refined face normal to S_c).
     */
    SurfaceCells(const FemDiscretization<dim> &space, const BodyConstraints<dim> &constraints,
                 const ContactSurface<dim> &surface, const std::vector<dealii::Tensor<1, 3>> &directions);

    /** @brief rhs = -K u_prescribed, through @p constraints' inhomogeneities. */
    void add_prescribed_rhs(const dealii::AffineConstraints<double> &constraints,
                            dealii::TrilinosWrappers::MPI::Vector   &rhs) const;

    /**
     * @brief r = K u at the dofs of S_c from the ghosted @p solution, a hanging
     * node's share moved to the nodes it hangs from.
     */
    void reactions(const dealii::TrilinosWrappers::MPI::Vector &solution,
                   const dealii::AffineConstraints<double>     &hanging,
                   dealii::TrilinosWrappers::MPI::Vector       &reaction) const;

  private:
    const FemDiscretization<dim>                                        &space;
    std::vector<typename dealii::DoFHandler<dim>::active_cell_iterator> cells;
    std::vector<dealii::FullMatrix<double>>                             matrices;
  };
} // namespace dualcontact
