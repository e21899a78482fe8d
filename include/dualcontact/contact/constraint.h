#pragma once

/**
 * @file
 * @brief The non-penetration condition at each surface point, in the one
 * form both conditions of (4.1) share: c . u <= g, the contact traction on the
 * body being t = p c with p <= 0 (compressive, the paper's sign).
 *
 * - normal gap: c = n (the body's outward normal), g = delta_N, the distance
 *   along n to the stamp: c . u = u_N, the outward normal displacement. On the
 *   half-space n = -e3 and delta_N = f - delta.
 * - linearized: Psi + u . grad Psi >= 0, divided by |grad Psi|:
 *   c = -grad Psi / |grad Psi| (minus the stamp normal), g = Psi / |grad Psi|.
 */

#include <dualcontact/contact/parameters.h>
#include <dualcontact/contact/surface_field.h>
#include <dualcontact/stamp/stamp.h>

#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

namespace dualcontact
{
  using dealii::Vector;

  /** @brief c and g at a set of surface points. */
  struct ContactConstraint
  {
    std::vector<Tensor<1, 3>> direction; ///< c
    Vector<double>            gap; ///< g [L]
    /** True when every c is -e3, so only normal components are needed. */
    bool normal_only = true;

    /** @brief Forget the points with g >= @p limit (beyond the greatest possible contact zone). */
    std::vector<unsigned int> within(double limit) const;
  };

  /**
   * @brief The contact frame of a point: c, then two unit tangents t1, t2 with
   * (c, t1, t2) right-handed; t1 is e1 made orthogonal to c (e2 if c is along
   * e1). SurfaceField components are taken in this frame.
   */
  std::array<Tensor<1, 3>, 3> contact_frame(const Tensor<1, 3> &c);

  /**
   * @brief The x3 component of the force the stamp exerts on the body, a
   * positive magnitude: the pressures @p traction (component 0, <= 0) acting
   * along the directions c over the points' @p areas, times @p symmetry for a
   * part model.
   */
  double total_normal_force(const SurfaceField &traction, const ContactConstraint &constraint,
                            const Vector<double> &areas, double symmetry);

  /**
   * @brief The in-plane force the stamp exerts on the body, (F_x, F_y, 0):
   * all components of @p traction along their frame vectors, over the areas
   * (a tilted direction c gives the pressure an in-plane part too).
   */
  Tensor<1, 3> tangential_force(const SurfaceField &traction, const ContactConstraint &constraint,
                                const Vector<double> &areas, double symmetry);

  /**
   * @brief The constraint at the body's surface points @p points, with
   * outward unit normals @p normals, for the stamp at approach @p depth.
   */
  ContactConstraint make_contact_constraint(const std::vector<Point<3>> &points,
                                            const std::vector<Tensor<1, 3>> &normals,
                                            const Stamp &stamp, double depth,
                                            Condition condition);

  /** @brief The half-space surface: points (x, y, 0), normals -e3. */
  ContactConstraint make_contact_constraint(const std::vector<Point<2>> &surface_points,
                                            const Stamp &stamp, double depth,
                                            Condition condition);
} // namespace dualcontact
