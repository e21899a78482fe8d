#pragma once

/**
 * @file
 * @brief The elastic body as seen from its candidate contact surface S_c.
 *
 * Both engines answer the same two questions about surface data at the
 * contact points, in the form of contact_condition.h (traction t = p c,
 * constraint displacement w = c . u):
 *  - compliance: the pressure p given, which w does the body show?
 *    (the Green's operator k{p} of (1.4); Neumann-to-Dirichlet)
 *  - stiffness: w prescribed (tangential traction zero), which p results?
 *    (the inverse, (2.3); Dirichlet-to-Neumann)
 * The primal iteration needs the first, the dual the second; the loop that
 * drives them is the same (projected_iteration.h).
 */

#include <deal.II/lac/vector.h>

#include <string>

namespace dualcontact
{
  using dealii::Vector;

  /** @brief Surface-to-surface maps of an elastic body. */
  class SurfaceOperator
  {
  public:
    virtual ~SurfaceOperator() = default;

    /** @brief Number of contact points (cells of the grid, or surface dofs). */
    virtual unsigned int n_points() const = 0;

    /** @brief w = compliance(p). Linear, symmetric positive definite. */
    virtual void compliance(const Vector<double> &p, Vector<double> &w) = 0;

    /**
     * @brief p = stiffness(w), the inverse of compliance. @p p holds a
     * starting guess on entry (warm start).
     */
    virtual void stiffness(const Vector<double> &w, Vector<double> &p) = 0;

    /** @brief Area of each contact point's share of S_c [L^2]. */
    virtual const Vector<double> &point_areas() const = 0;

    /** @brief Number of compliance/stiffness applications so far, and their time. */
    unsigned int n_applications = 0;
    double       application_seconds = 0;
  };

  /** @brief Thrown when a linear solve inside an operator fails. */
  class LinearSolverFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace dualcontact
