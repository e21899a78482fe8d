#pragma once

/**
 * @file
 * @brief The FEM body's fields for ParaView: displacement, stress components
 * and von Mises stress, and the contact fields on S_c; one .vtu per rank and
 * a .pvtu record, each file whole or not at all.
 */

#include <dualcontact/engine/fem/contact_surface.h>

#include <deal.II/lac/trilinos_vector.h>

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

  template <int dim>
  void write_volume_fields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                           const dealii::TrilinosWrappers::MPI::Vector &solution,
                           const ContactPointFields &fields, const std::string &directory,
                           const std::string &stem);
} // namespace dualcontact
