#pragma once

/**
 * @file
 * @brief The FEM body's fields for ParaView: the displacement, the stress
 * tensor (at every output point, from the displacement's gradient) and the
 * von Mises stress (per cell), and the contact fields on S_c, scalars and
 * vectors; one .vtu per rank and a .pvtu record, each file whole or not at
 * all.
 */

#include <dualcontact/engine/fem/contact_surface.h>

#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  /**
   * @brief Named fields on the contact points, by point index, written as
   * given (nodal values on S_c, zero elsewhere): the pressure's magnitude,
   * the gap, the contact set, and with friction the tangential traction and
   * the stick/slip status.
   */
  using ContactPointFields = std::vector<std::pair<std::string, const dealii::Vector<double> *>>;

  /**
   * @brief Named vectors on the contact points, by their x1, x2, x3
   * components (the traction the stamp exerts, the rolling slip), written
   * as the body's vector fields are (x1, x3 in plane strain); zero off S_c.
   */
  using ContactPointVectors =
    std::vector<std::pair<std::string, std::array<const dealii::Vector<double> *, 3>>>;

  template <int dim>
  void write_volume_fields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                           const dealii::TrilinosWrappers::MPI::Vector &solution,
                           const ContactPointFields &fields, const ContactPointVectors &vectors,
                           const std::string &directory, const std::string &stem);
} // namespace dualcontact
