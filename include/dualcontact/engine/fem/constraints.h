#pragma once

/**
 * @file
 * @brief The constraints of the body's displacement: hanging nodes, the
 * fixed part S_u, symmetry planes, and for the dual map the contact lines
 * c_k . u(x_k) = w_k at every node of S_c.
 */

#include <dualcontact/engine/fem/contact_surface.h>

#include <deal.II/lac/affine_constraints.h>

namespace dualcontact
{
  template <int dim>
  class BodyConstraints
  {
  public:
    explicit BodyConstraints(const FemDiscretization<dim> &space);

    /** @brief Hanging nodes, S_u and symmetry planes: the primal system's. */
    const dealii::AffineConstraints<double> &without_contact() const { return base; }

    /** @brief Hanging nodes alone (to move a hanging node's reaction to its masters). */
    const dealii::AffineConstraints<double> &hanging_nodes() const { return hanging; }

    /**
     * @brief Into @p c: the base constraints plus c_k . u = w_k at the nodes of
     * @p surface along @p directions (@p w null: w = 0); with @p held only
     * at the nodes it marks (the active-set step's contact set). Built whole
     * every time rather than merged: close() must resolve the chains
     * hanging node -> contact node with the current values.
     */
    void with_contact(dealii::AffineConstraints<double> &c, const ContactSurface<dim> &surface,
                      const std::vector<dealii::Tensor<1, 3>> &directions,
                      const dealii::Vector<double> *w, const std::vector<bool> *held = nullptr) const;

  private:
    const FemDiscretization<dim>     &space;
    dealii::AffineConstraints<double> base, hanging;

    void make(dealii::AffineConstraints<double> &c, const ContactSurface<dim> *surface,
              const std::vector<dealii::Tensor<1, 3>> *directions, const dealii::Vector<double> *w,
              const std::vector<bool> *held) const;
  };
} // namespace dualcontact
