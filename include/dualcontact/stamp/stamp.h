#pragma once

/**
 * @file
 * @brief The rigid stamp's geometry. Its lowest point sits on the axis
 * x = y = 0; at approach delta the stamp surface is x3 = delta - f(x, y),
 * f >= 0 its height above that point (x3 into the body, doc/conventions.md).
 * Each shape is one file in source/stamp/, registered by name in
 * source/stamp/register.cc.
 */

#include <dualcontact/base/input_error.h>
#include <dualcontact/base/registry.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>

namespace dualcontact
{
  using dealii::ParameterHandler;
  using dealii::Point;
  using dealii::Tensor;

  class Stamp;

  /**
   * @brief The Stamp subsection: the shape, its size, and the stamp made
   * from them and from the shape's own entries (its own subsection of
   * Stamp, which the shape declares and reads itself).
   */
  struct StampParameters
  {
    std::string shape; ///< a registered stamp name
    double      radius; ///< sphere/paraboloid radius R, or punch radius a [L]
    std::shared_ptr<const Stamp> stamp = nullptr; ///< made by parse(); empty: make_stamp() makes one

    static void declare(ParameterHandler &prm);
    /** @brief Reads the entries and builds the stamp once, so that a bad entry is an input error. */
    void parse(ParameterHandler &prm, const EntryLocator &locate);
  };

  /** @brief A rigid stamp shape. */
  class Stamp
  {
  public:
    virtual ~Stamp() = default;

    /** @brief f(x, y) >= 0; a large finite value where the stamp cannot reach. */
    virtual double height(const Point<2> &p) const = 0;

    /**
     * @brief Whether the stamp's face lies above @p p: false beyond a flat
     * punch's edge, where height() is the large value of its side wall.
     * Contact that ends there ends with the stamp, not with the modelled
     * surface.
     */
    virtual bool reaches(const Point<2> & /*p*/) const { return true; }

    /** @brief grad f. */
    virtual Tensor<1, 2> height_gradient(const Point<2> &p) const = 0;

    /**
     * @brief A function Psi of space, >= 0 outside the stamp at approach
     * @p depth and 0 on its surface, and its gradient, at the point @p x:
     * used by the linearized condition Psi + u . grad Psi >= 0. The default
     * is Psi = x3 - delta + f(x1, x2); the sphere overrides it with the exact
     * distance to its surface.
     */
    virtual double       level_set(const Point<3> &x, double depth) const;
    virtual Tensor<1, 3> level_set_gradient(const Point<3> &x, double depth) const;

    /**
     * @brief Distance t from @p x along the unit vector @p n to the stamp's
     * surface (negative where x is inside the stamp), the initial normal gap
     * delta_N; a large value where the ray misses the stamp.
     */
    double distance_along(const Point<3> &x, const Tensor<1, 3> &n, double depth) const;

    /** @brief The gap value standing for "out of reach" [L]. */
    static constexpr double out_of_reach = 1e30;

    /** @brief The entry to name when the stamp's surface is at fault. */
    virtual std::string defining_entry() const { return "Stamp/Shape"; }

    /** @brief Radius of curvature at the tip for Hertz's comparison; 0: flat or none. */
    virtual double hertz_radius() const { return 0.; }

    /** @brief True when Hertz's paraboloid only approximates this shape (the sphere). */
    virtual bool hertz_is_approximate() const { return false; }

    /** @brief A closed-form total force at approach @p depth, or a negative value if none. */
    virtual double closed_form_force(double /*depth*/, double /*contact_modulus*/) const
    {
      return -1;
    }
  };

  /**
   * @brief Stamps are made from the shape and size and from their own
   * entries: the ParameterHandler is inside subsection Stamp, where each
   * shape's registered declare function puts its own subsection.
   */
  using StampRegistry = Registry<Stamp, const StampParameters &, ParameterHandler &>;

  /** @brief Every stamp shape, by name. */
  const StampRegistry &stamp_registry();

  /**
   * @brief The stamp the scene describes: the one parse() made, else one of
   * that shape and size with its own entries at their defaults.
   */
  std::shared_ptr<const Stamp> make_stamp(const StampParameters &parameters);
} // namespace dualcontact
