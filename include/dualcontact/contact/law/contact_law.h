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
  /**
   * @brief How much tangential traction a point in contact can carry: the
   * radius of its friction disc, g + f p at the pressure p > 0 (Tresca's g,
   * Coulomb's f), and none where the point is not pressed.
   */
  struct FrictionBound
  {
    double constant = 0; ///< g, a traction
    double slope    = 0; ///< f, per unit pressure

    double at(const double pressure) const { return pressure > 0 ? constant + slope * pressure : 0.; }
    /** @brief The largest tangential force: g A + f P over the contact area A carrying P. */
    double limit(const double normal_force, const double contact_area) const
    {
      return constant * contact_area + slope * normal_force;
    }
    bool any() const { return constant > 0 || slope > 0; }
  };

  class ContactLaw
  {
  public:
    virtual ~ContactLaw() = default;

    /** @brief 1 (normal only) or 3 (normal and two tangential). */
    virtual unsigned int n_components() const = 0;

    /** @brief The friction disc's radius; none without friction. */
    virtual FrictionBound friction_bound() const { return {}; }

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
