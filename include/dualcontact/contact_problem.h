#pragma once

/**
 * @file
 * @brief The primal (Section 1) and dual (Section 2) forms of the contact
 * problem, as a projected gradient step x <- min(x - rho r(x), bound) that
 * the one loop of projected_iteration.h drives.
 *
 * - primal: x = p (pressure, <= 0), r = w(p) - g, bound 0          (1.3)
 * - dual:   x = w (= u_N), r = sigma_N(w), bound g                  (2.4)
 */

#include <dualcontact/surface_operator.h>

#include <memory>

namespace dualcontact
{
  /** @brief What the surface looks like at an iterate. */
  struct SurfaceState
  {
    Vector<double> pressure; ///< contact pressure, the paper's sign (<= 0 compressive) [S]
    Vector<double> displacement; ///< w = c . u, the constraint displacement [L]
    Vector<double> contact; ///< 1 where the point is in contact, else 0
  };

  /** @brief One of the two saddle-point iterations. */
  class ContactProblem
  {
  public:
    ContactProblem(SurfaceOperator &body, const Vector<double> &gap);
    virtual ~ContactProblem() = default;

    virtual std::string name() const = 0;

    /**
     * @brief x^0: the primal starts from a uniform compressive pressure of
     * magnitude @p pressure (the paper's p^0 = 1); the dual from
     * u_N^0 = min(delta_N, 0).
     */
    virtual void initial_iterate(double pressure, Vector<double> &x) = 0;

    /** @brief The projection bound: x <= bound. */
    virtual const Vector<double> &bound() const = 0;

    /** @brief r(x), filling state() for this x. */
    virtual void evaluate(const Vector<double> &x, Vector<double> &r) = 0;

    /** @brief The linear part of r, for the step-size estimate. */
    virtual void apply_linear(const Vector<double> &v, Vector<double> &out) = 0;

    const SurfaceState &state() const { return current; }
    SurfaceOperator    &body() { return surface; }

    /** @brief The gap g may change (prescribed force moves the stamp). */
    void set_gap(const Vector<double> &new_gap) { gap = new_gap; }

  protected:
    SurfaceOperator &surface;
    Vector<double>   gap;
    Vector<double>   zero;
    SurfaceState     current;
  };

  /** @brief Iterate on the pressure, (1.3). */
  class PrimalProblem : public ContactProblem
  {
  public:
    using ContactProblem::ContactProblem;
    std::string name() const override { return "primal"; }
    void        initial_iterate(double pressure, Vector<double> &x) override;
    const Vector<double> &bound() const override { return zero; }
    void evaluate(const Vector<double> &x, Vector<double> &r) override;
    void apply_linear(const Vector<double> &v, Vector<double> &out) override;
  };

  /** @brief Iterate on the normal displacement, (2.4). */
  class DualProblem : public ContactProblem
  {
  public:
    using ContactProblem::ContactProblem;
    std::string name() const override { return "dual"; }
    void        initial_iterate(double pressure, Vector<double> &x) override;
    const Vector<double> &bound() const override { return gap; }
    void evaluate(const Vector<double> &x, Vector<double> &r) override;
    void apply_linear(const Vector<double> &v, Vector<double> &out) override;

  private:
    Vector<double> warm_start;
  };

  /** @brief "primal" or "dual". */
  std::unique_ptr<ContactProblem> make_contact_problem(const std::string &algorithm,
                                                       SurfaceOperator &body,
                                                       const Vector<double> &gap);
} // namespace dualcontact
