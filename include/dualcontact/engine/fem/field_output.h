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

namespace dualcontact
{
  /** @brief Fields on the contact points, by point index. */
  struct ContactPointFields
  {
    const dealii::Vector<double> &pressure; ///< the paper's sign (<= 0); written as a magnitude
    const dealii::Vector<double> &gap;
    const dealii::Vector<double> &contact; ///< 1 in contact, 0 elsewhere
  };

  template <int dim>
  void write_volume_fields(const FemDiscretization<dim> &space, const ContactSurface<dim> &surface,
                           const dealii::TrilinosWrappers::MPI::Vector &solution,
                           const ContactPointFields &fields, const std::string &directory,
                           const std::string &stem);
} // namespace dualcontact
