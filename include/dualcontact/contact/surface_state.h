#pragma once

/**
 * @file
 * @brief What the contact surface looks like at an iterate: the traction and
 * displacement fields and which points are separated, sticking or slipping.
 */

#include <dualcontact/contact/surface_field.h>

#include <deal.II/base/index_set.h>

namespace dualcontact
{
  /** @brief The contact status of every point, as index sets. */
  struct ContactSets
  {
    dealii::IndexSet separated; ///< no contact: traction zero
    dealii::IndexSet stick; ///< in contact, no relative tangential motion
    dealii::IndexSet slip; ///< in contact, the friction bound reached (frictionless: everywhere)

    explicit ContactSets(const unsigned int n_points = 0)
      : separated(n_points)
      , stick(n_points)
      , slip(n_points)
    {}

    bool         in_contact(const unsigned int k) const { return !separated.is_element(k); }
    unsigned int n_in_contact() const { return separated.size() - separated.n_elements(); }

    /** @brief 1 where in contact, 0 elsewhere (for the field files). */
    Vector<double> contact_indicator() const
    {
      Vector<double> v(separated.size());
      for (unsigned int k = 0; k < v.size(); ++k)
        v[k] = in_contact(k) ? 1. : 0.;
      return v;
    }

    /** @brief 0 separated, 1 stick, 2 slip (for the field files, with friction). */
    Vector<double> status_indicator() const
    {
      Vector<double> v(separated.size());
      for (unsigned int k = 0; k < v.size(); ++k)
        v[k] = stick.is_element(k) ? 1. : slip.is_element(k) ? 2. : 0.;
      return v;
    }
  };

  struct SurfaceState
  {
    SurfaceField traction; ///< component 0: the pressure, the paper's sign (<= 0 compressive) [S]
    SurfaceField displacement; ///< component 0: w = c . u, the constraint displacement [L]
    ContactSets  sets;
    /** Rolling only (empty otherwise): the slip per unit rolling distance,
        v_T' / |v_c|, components 1, 2 in the contact frame [-]. */
    SurfaceField rolling_slip;

    /**
     * @brief The normal traction p, the paper's sign (<= 0 in contact). What
     * is reported and written is its magnitude, SurfaceOperator::pressure_field().
     */
    Vector<double> normal_traction() const { return traction.component(0); }
    /** @brief The normal displacement w = c . u. */
    Vector<double> normal_displacement() const { return displacement.component(0); }
  };
} // namespace dualcontact
