#pragma once

/**
 * @file
 * @brief A difference scheme for the paper's "differential equation"
 * p' = P{Phi(k{p})} (Section 3): how x^{N+1} follows from x^N and r(x^N).
 * The first-order scheme is the paper's update (1.3)/(2.4). Each scheme is
 * one file in source/iteration/, registered in register.cc; the driver
 * knows nothing but this interface.
 */

#include <dualcontact/base/registry.h>
#include <dualcontact/contact/formulation.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace dualcontact
{
  /**
   * @brief What a scheme can do, registered with it (Registry::traits):
   * the scene check asks for these without making the scheme.
   */
  struct SchemeTraits
  {
    /** The largest stable step as a multiple of 2 / lambda_max (what 'fraction of stable limit' multiplies). */
    double stable_step_factor = 1.;
    /**
     * The change |x^{N+1} - x^N| of a stable run never grows (first order:
     * the projected step is an averaged map); the monitor's oscillation
     * check depends on it.
     */
    bool monotone = false;
    /** It uses the step rho (else no step estimate is made). */
    bool uses_step = true;
    /** It can step a law with tangential components (friction). */
    bool handles_friction = true;
    /**
     * It converges when the residual's linear part is not symmetric (steady
     * rolling solved directly: the difference along x1); momentum and
     * conjugate directions need a symmetric one.
     */
    bool handles_unsymmetric = false;
    /** It can step the dual form (the displacement bounded by the gap). */
    bool handles_dual = true;
    /** It needs the form's precondition() (Formulation). */
    bool needs_preconditioner = false;
    /**
     * residual_by_linearity()'s r comes from a solve of the iterate itself,
     * as exact as an evaluation: the driver does not evaluate the iterate
     * that ends the run again.
     */
    bool residual_is_solved = false;
    /**
     * The first iterate starts from a contact set, so that a guess of it
     * (Formulation::expect_contact, the nested start of app/nested_start.h)
     * is used.
     */
    bool starts_from_contact_set = false;
    /**
     * Values held per contact point and traction component while it runs,
     * the formulation's fields, the scheme's vectors and a half-space's
     * profiles included: what a large grid's memory estimate counts
     * (measured on the half-space, benchmarks/halfspace_scale/README.md).
     */
    double values_per_point = 28;
  };

  class Scheme;
  template <>
  struct PluginTraits<Scheme>
  {
    using type = SchemeTraits;
  };

  class Scheme
  {
  public:
    explicit Scheme(const SchemeTraits &traits)
      : traits(traits)
    {}
    virtual ~Scheme() = default;

    const SchemeTraits traits;

    /** @brief Begin a run at @p x (forgets any momentum). */
    virtual void start(const SurfaceField &x) = 0;

    /**
     * @brief x <- x^{N+1}, given x = x^N and @p r = r(x^N), with step @p rho.
     * A scheme may apply the form's linear part (apply_linear) itself.
     */
    virtual void advance(Formulation &form, double rho, const SurfaceField &r,
                         SurfaceField &x) = 0;

    /**
     * @brief After advance(): when x moved exactly along a direction whose
     * image under the form's linear part the scheme has just computed,
     * @p r <- r(x) by linearity, r + tau A d, and true; the driver then skips
     * the evaluation (on a finite body one elastic solve). False, @p r
     * untouched, when the projection or a freed point changed the step.
     */
    virtual bool residual_by_linearity(SurfaceField &) { return false; }

    /**
     * @brief A scheme that solves for each iterate (the active-set step)
     * makes the first one itself from @p x, with its residual @p r, and
     * returns true; the driver then evaluates nothing. False: the driver
     * evaluates x^0.
     */
    virtual bool first_iterate(Formulation &, SurfaceField &, SurfaceField &) { return false; }


    /**
     * @brief False when the last iterate was solved loosely (the active-set
     * step's new sets): a change below the tolerance does not end the run
     * on it, since a loose solve from a good start may barely move.
     */
    virtual bool iterate_may_end() const { return true; }

  };

  /**
   * @brief y = P(x - rho r): the paper's projected step, shared by the
   * schemes (the accelerated one takes it from an extrapolated point).
   */
  inline void projected_step(const Formulation &form, const double rho, const SurfaceField &x,
                             const SurfaceField &r, SurfaceField &y)
  {
    y = x;
    Vector<double>       &v = y.values();
    const Vector<double> &g = r.values();
    for (unsigned int i = 0; i < v.size(); ++i)
      v[i] -= rho * g[i];
    form.project(y);
  }

  /**
   * @brief A first guess of the contact set before anything is solved: the
   * points where the stamp overlaps the undeformed body by at least half
   * its deepest overlap. Hertz's contact radius is that of half the
   * approach (a^2 = R delta where the overlap's is 2 R delta): exact for a
   * paraboloid on a half-space, a flat punch's whole face, and for other
   * bodies a start the steps correct both ways. The whole overlap would be
   * a set too large by sqrt(2) in radius, and as a step moves the rim by a
   * few rows of nodes, the count would grow with the mesh.
   */
  inline std::vector<bool> half_overlap_contact(const Vector<double> &gap)
  {
    double deepest = 0;
    for (const double g : gap)
      deepest = std::min(deepest, g);
    std::vector<bool> in_contact(gap.size());
    for (unsigned int k = 0; k < gap.size(); ++k)
      in_contact[k] = gap[k] <= 0.5 * deepest && gap[k] <= 0;
    return in_contact;
  }

  using SchemeRegistry = Registry<Scheme>;

  const SchemeRegistry &scheme_registry();
} // namespace dualcontact
