#pragma once

/**
 * @file
 * @brief What every friction law shares: three traction components, and the
 * tangential traction held in a disc whose radius the law gives
 * (ContactLaw::friction_bound). A friction law derives from FrictionDisc
 * and says only how it reads its entries and what its bound is.
 */

#include <dualcontact/contact/law/contact_law.h>

namespace dualcontact
{
  class FrictionDisc : public ContactLaw
  {
  public:
    unsigned int n_components() const override { return 3; }

    /**
     * @brief The normal component onto <= @p bound ((1.3)); a tangential
     * traction outside the disc is brought back to its edge along its own
     * direction ((4.5)), one inside stays.
     */
    void project(SurfaceField &x, const Vector<double> &bound) const override;

    /**
     * @brief A point in contact slips where its tangential traction is on
     * the disc's edge, or would be put there by the next projected step
     * from @p trial; one inside sticks.
     */
    ContactSets classify(const SurfaceState &state, const SurfaceField &trial,
                         const std::vector<bool> &in_contact) const override;
  };
} // namespace dualcontact
