#pragma once

/**
 * @file
 * @brief The primal (Section 1) and dual (Section 2) forms of the contact
 * problem, as a projected step x <- P(x - rho r(x)) that the schemes of
 * iteration/ take and the driver repeats.
 *
 * - primal: x = traction (pressure p <= 0), r = u(p) - g, bound 0       (1.3)
 *   with friction also r_T = u_T - u_T^target                          (4.4)
 * - dual:   x = displacement (u_N), r = sigma_N(u_N), bound g           (2.4)
 * The projection P is the contact law's.
 */

#include <dualcontact/contact/law/contact_law.h>
#include <dualcontact/contact/parameters.h>
#include <dualcontact/engine/surface_operator.h>

#include <functional>
#include <memory>
#include <optional>

namespace dualcontact
{
  class Formulation
  {
  public:
    Formulation(SurfaceOperator &body, const ContactLaw &law, const Vector<double> &gap);
    virtual ~Formulation() = default;

    /**
     * @brief x^0: the primal starts from a uniform compressive pressure of
     * magnitude @p pressure (the paper's p^0 = 1); the dual from
     * u_N^0 = min(delta_N, 0).
     */
    virtual void initial_iterate(double pressure, SurfaceField &x) const = 0;

    /** @brief r(x), filling state() for this x. */
    virtual void evaluate(const SurfaceField &x, SurfaceField &r) = 0;

    /**
     * @brief Fill state() for @p x from its residual @p r known without an
     * evaluation (a scheme's r + tau A d): no solve. Only where r is affine
     * in x, that is without a target rule.
     */
    virtual void accept_residual(const SurfaceField &x, const SurfaceField &r) = 0;

    /** @brief The linear part of r, for the step-size estimate. */
    virtual void apply_linear(const SurfaceField &v, SurfaceField &out) = 0;

    /**
     * @brief The whole linear part of r, a target rule's included: r(x + v)
     * - r(x) (a Newton step's operator); apply_linear() where there is no
     * rule (always on the dual form, which takes no friction).
     */
    virtual void apply_residual_linear(const SurfaceField &v, SurfaceField &out) = 0;

    /**
     * @brief z ~ (the whole linear part)^{-1} r: precondition() after the
     * rule's inverse, if the rule has one, whose result is cut to the
     * points @p kept (where the rows of a Newton step's system are: the
     * inverse of the rolling difference carries r downstream of them);
     * false as precondition() is.
     */
    virtual bool precondition_residual(const SurfaceField &r, SurfaceField &z,
                                       const std::vector<bool> &kept) = 0;

    /**
     * @brief z ~ (the linear part)^{-1} r, cheaply (the body's approximate
     * stiffness for the primal form, its approximate compliance for the
     * dual); false when the body offers none.
     */
    virtual bool precondition(const SurfaceField &r, SurfaceField &z) = 0;

    /**
     * @brief The active-set step (iteration/active_set.cc): one solve of
     * the contact problem with x held at its bound on the points @p
     * at_bound and the residual zero on the others, normal component only.
     * Primal: the bound points are out of contact (p = 0), the others held
     * on the stamp; dual: the bound points are held on the stamp (u_N = g),
     * the others free of traction. Both are SurfaceOperator::
     * solve_with_contact_set, to @p relative_tolerance (0: the body's full
     * accuracy). @p x is the solve's, not projected: a free point that
     * passes its bound is one the step binds next.
     */
    virtual void solve_at_bound(const std::vector<bool> &at_bound, SurfaceField &x, SurfaceField &r,
                                double relative_tolerance) = 0;

    /** @brief x onto the admissible set: the law's projection with this form's bound. */
    void project(SurfaceField &x) const { law.project(x, normal_bound()); }

    /** @brief What the normal component of x may not exceed: 0 (primal) or g (dual). */
    const Vector<double> &bound() const { return normal_bound(); }

    /** @brief The gap g may change (prescribed force moves the stamp). */
    void set_gap(const Vector<double> &new_gap) { gap = new_gap; }
    const Vector<double> &gap_values() const { return gap; }

    /**
     * @brief Where x is at its bound when the points @p in_contact touch the
     * stamp: those points (dual), or the others (primal).
     */
    virtual std::vector<bool> at_bound_when(const std::vector<bool> &in_contact) const = 0;

    /**
     * @brief A guess of the points in contact (a coarser mesh's answer,
     * app/nested_start.h) for a scheme that starts from a contact set; the
     * next run of the iteration takes it (take_expected_contact), later
     * ones start as they would without it.
     */
    void expect_contact(std::vector<bool> in_contact) { expected_contact = std::move(in_contact); }
    std::optional<std::vector<bool>> take_expected_contact()
    {
      auto guess = std::move(expected_contact);
      expected_contact.reset();
      return guess;
    }

    /**
     * @brief The tangential displacement a sticking point must have
     * (components 1, 2 in the contact frame; zero at first): the stamp's
     * rigid tangential motion added to where the point was at the last load
     * step, so that stick means no slip within the step.
     */
    void set_tangential_target(const SurfaceField &target) { tangential_target = target; }
    const SurfaceField &fixed_tangential_target() const { return tangential_target; }

    /**
     * @brief Or a rule that makes the target from the state of each iterate
     * (steady rolling solved directly, the paper's (4.4) with the current
     * displacement); an empty rule goes back to the fixed target.
     */
    using TargetRule = std::function<SurfaceField(const SurfaceState &)>;
    /** @brief The inverse of the rule's linear part (RollingKinematics::undo_difference). */
    using TargetInverse = std::function<SurfaceField(const SurfaceField &)>;
    void set_target_rule(TargetRule rule, TargetInverse inverse = {})
    {
      target_rule    = std::move(rule);
      target_inverse = std::move(inverse);
    }

    /** @brief False when a target rule makes the residual's linear part unsymmetric. */
    bool symmetric() const { return !target_rule; }

    /**
     * @brief The step rho of the projected iteration, for the stick/slip
     * decision: a point in contact slips where the next projected step,
     * from t - rho r, would leave the friction disc (0, no step: where its
     * traction is on the disc's edge).
     */
    void set_step(const double rho) { step = rho; }

    const SurfaceState &state() const { return current; }
    /** @brief The points' areas: the surface operators are self-adjoint in sum_k A_k a_k b_k. */
    const Vector<double> &point_areas() const { return surface.point_areas(); }
    unsigned int        n_points() const { return surface.n_points(); }
    unsigned int        n_components() const { return law.n_components(); }
    FrictionBound       friction_bound() const { return law.friction_bound(); }

  protected:
    SurfaceOperator  &surface;
    const ContactLaw &law;
    Vector<double>    gap;
    SurfaceField      tangential_target;
    TargetRule        target_rule;
    TargetInverse     target_inverse;
    SurfaceState      current;
    std::optional<std::vector<bool>> expected_contact;

    /** @brief What the normal component of x may not exceed. */
    virtual const Vector<double> &normal_bound() const = 0;
    double            step = 0;

    /** @brief state().sets from the points this form finds in contact and the residual @p r. */
    void classify(const std::vector<bool> &in_contact, const SurfaceField &r);
  };

  /** @brief The form @p algorithm names, on @p body under @p law. */
  std::unique_ptr<Formulation> make_formulation(Algorithm algorithm, SurfaceOperator &body,
                                                const ContactLaw &law, const Vector<double> &gap);
} // namespace dualcontact
