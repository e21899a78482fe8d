#pragma once

/**
 * @file
 * @brief A contact law: how many traction components a point carries, the
 * projection of an iterate onto its admissible set (the P of (1.3), (2.4)
 * and (4.5)), and the split of the points in contact into stick and slip.
 * Each law is one file in source/contact/law/, registered in register.cc.
 */

#include <dualcontact/base/registry.h>
#include <dualcontact/contact/surface_state.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <vector>

namespace dualcontact
{
  class ContactLaw
  {
  public:
    virtual ~ContactLaw() = default;

    /** @brief 1 (normal only) or 3 (normal and two tangential). */
    virtual unsigned int n_components() const = 0;

    /** @brief f of a friction law; 0 without friction. */
    virtual double friction_coefficient() const { return 0; }

    /**
     * @brief Project @p x in place: its normal component onto <= @p normal_bound
     * (p <= 0 for the primal iteration, u_N <= delta_N for the dual), the
     * tangential ones as the law asks.
     */
    virtual void project(SurfaceField &x, const Vector<double> &normal_bound) const = 0;

    /**
     * @brief Status sets, given which points the formulation finds in
     * contact. @p trial is the traction the next projected step starts from,
     * t - rho r (empty when the scheme takes no step): a law with friction
     * lets a point slip where the trial leaves its disc, so that the
     * decision carries the iteration's own tolerance, not a rounding band
     * on the disc's edge.
     */
    virtual ContactSets classify(const SurfaceState &state, const SurfaceField &trial,
                                 const std::vector<bool> &in_contact) const = 0;
  };

  /** @brief Laws are made from their own entries, inside subsection Contact. */
  using ContactLawRegistry = Registry<ContactLaw, dealii::ParameterHandler &>;

  const ContactLawRegistry &contact_law_registry();
} // namespace dualcontact
