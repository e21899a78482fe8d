#pragma once

/**
 * @file
 * @brief The elastic body as seen from its candidate contact surface S_c.
 *
 * Both engines answer the same two questions about surface fields at the
 * contact points, components in each point's contact frame
 * (contact/constraint.h: normal c, tangents t1, t2):
 *  - compliance: the traction given, which displacement does the body show?
 *    (the Green's operator k{p} of (1.4); Neumann-to-Dirichlet)
 *  - stiffness: the displacement prescribed, which traction results?
 *    (the inverse, (2.3); Dirichlet-to-Neumann). With the normal component
 *    alone the tangential traction is zero, as (2.3) asks.
 * A field with only the normal component is the normal block of the same
 * map, not another code path. The primal iteration needs the first, the
 * dual the second; the loop that drives them is the same.
 */

#include <dualcontact/contact/surface_field.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace dualcontact
{
  /** @brief Surface-to-surface maps of an elastic body. */
  class SurfaceOperator
  {
  public:
    virtual ~SurfaceOperator() = default;

    /** @brief Number of contact points (cells of the grid, or surface nodes). */
    virtual unsigned int n_points() const = 0;

    /** @brief The most components per point the operator maps (1 or 3). */
    virtual unsigned int max_components() const = 0;

    /** @brief u = compliance(t). Linear, symmetric positive definite. */
    virtual void compliance(const SurfaceField &t, SurfaceField &u) = 0;

    /**
     * @brief t = stiffness(u), the inverse of compliance. @p t holds a
     * starting guess on entry (warm start).
     */
    virtual void stiffness(const SurfaceField &u, SurfaceField &t) = 0;

    /**
     * @brief t ~ stiffness(u), cheaply: the preconditioner of the primal
     * form's conjugate gradients. Symmetric positive definite in the
     * area-weighted product, and spectrally close to the stiffness on any
     * subset of the points (the free set the gradient is cut to). False,
     * and @p t untouched, when the body has none.
     */
    virtual bool approximate_stiffness(const SurfaceField &, SurfaceField &) { return false; }

    /** @brief u ~ compliance(t), cheaply: the same for the dual form. */
    virtual bool approximate_compliance(const SurfaceField &, SurfaceField &) { return false; }

    /**
     * @brief The contact problem under a fixed contact set, the active-set
     * step: the points @p held are held on the stamp (u_N = @p gap there),
     * the others are free of traction. Returns the normal pressure @p p
     * (zero off the held points) and the normal displacement @p w at every
     * point (where the stamp holds, w = gap). Solved here by conjugate
     * gradients on the compliance's block on the held points, which any
     * body has; a body that can hold the points directly overrides it (the
     * FEM body: one elastic solve). @p relative_tolerance 0 solves to the
     * body's full accuracy; above 0, to that fraction of the load only (an
     * early active-set step, which has only to find the next set).
     */
    virtual void solve_with_contact_set(const std::vector<bool> &held, const Vector<double> &gap,
                                        SurfaceField &p, SurfaceField &w, double relative_tolerance);

    /** @brief Area of each contact point's share of S_c [L^2]. */
    virtual const Vector<double> &point_areas() const = 0;

    /**
     * @brief The contact pressure as a field's values at the points (signed:
     * <= 0, compressive), from the iteration's nodal pressures (nodal force
     * / area): those, with a tension left by the tolerance read as 0,
     * wherever a nodal force is a pressure times an area; not on quadratic
     * triangles, whose vertex forces are near zero under any pressure (the
     * FEM body solves with its consistent surface mass there).
     */
    virtual Vector<double> pointwise_pressure(const Vector<double> &nodal) const
    {
      Vector<double> p(nodal);
      for (auto &v : p)
        v = std::min(v, 0.);
      return p;
    }

    /**
     * @brief The contact pressure as every output reports it: the magnitude
     * of the compressive pointwise_pressure() (>= 0), from the signed nodal
     * normal tractions @p normal_traction (doc/conventions.md).
     */
    Vector<double> pressure_field(const Vector<double> &normal_traction) const
    {
      Vector<double> p = pointwise_pressure(normal_traction);
      for (auto &v : p)
        v = 0. - v; // 0 - v: no "-0" in the files
      return p;
    }

    /**
     * @brief What the next maps are for: an iterate's evaluation, or the
     * image of a search direction (a scheme's line minimum), which only
     * steers the step; the driver evaluates every iterate that may end the
     * run. A body that solves iteratively may solve a direction's image
     * less accurately (the FEM body does, doc/theory.md section 8).
     */
    enum class Use
    {
      evaluation,
      direction
    };
    Use use = Use::evaluation;

    /** @brief Number of compliance/stiffness applications so far, and their time. */
    unsigned int n_applications      = 0;
    double       application_seconds = 0;

  private:
    Vector<double> held_pressure; ///< the last contact-set solve's, its next start
  };

  /** @brief Marks the maps made in its scope as a direction's image. */
  class DirectionImage
  {
  public:
    explicit DirectionImage(SurfaceOperator &body)
      : body(body)
    {
      body.use = SurfaceOperator::Use::direction;
    }
    ~DirectionImage() { body.use = SurfaceOperator::Use::evaluation; }
    DirectionImage(const DirectionImage &) = delete;
    DirectionImage &operator=(const DirectionImage &) = delete;

  private:
    SurfaceOperator &body;
  };

  /** @brief Thrown when a linear solve inside an operator fails. */
  class LinearSolverFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace dualcontact
