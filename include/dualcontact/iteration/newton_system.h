#pragma once

/**
 * @file
 * @brief One semismooth Newton step for Coulomb friction on the primal form
 * (iteration/semismooth_newton.cc): the sets of the points from an iterate,
 * and the contact problem linearised on them, solved by GMRES.
 *
 * With y = t - c r(t), the fixed point t = P(y) is, point by point:
 *  - separated (y_N >= 0): t = 0;
 *  - stick (|y_T| <= b(|y_N|)): r = 0, all components;
 *  - slip: r_N = 0 and t_T = b(|y_N|) y_T / |y_T|,
 * with the disc's radius b(p) = g + f p (ContactLaw::friction_bound).
 * Linearised at the current y, a slip point's tangential traction splits
 * along n = y_T / |y_T| and the normal m to it in the tangent plane:
 *    n . t_T = g - f t_N                   the disc's radius, exactly
 *    m . r_T + (1 - kappa)/(kappa c) m . t_T = 0,   kappa = b(|y_N|) / |y_T|
 * The first is eliminated (t_T = (g - f t_N) n + s m; g n is the one
 * constant part, zero under Coulomb's law), so a slip point carries
 * the unknowns t_N and s and a stick point t: the system is r's linear part
 * (Formulation::apply_residual_linear) on those rows, unsymmetric under
 * friction and rolling.
 */

#include <dualcontact/contact/formulation.h>

#include <array>
#include <vector>

namespace dualcontact
{
  enum class PointStatus : unsigned char
  {
    separated,
    stick,
    slip
  };

  /** @brief The sets of one Newton step, with each slip point's linearisation. */
  struct NewtonSets
  {
    std::vector<PointStatus>           status;
    std::vector<std::array<double, 2>> direction; ///< n at a slip point, tangent components
    std::vector<double>                rotation; ///< (1 - kappa)/(kappa c) at a slip point
    FrictionBound                      bound;    ///< the friction disc's radius

    /** @brief From the iterate @p t and its residual @p r, with step @p c and the law's @p bound. */
    static NewtonSets from_iterate(const SurfaceField &t, const SurfaceField &r, double c,
                                   const FrictionBound &bound);

    /** @brief Before anything is known: sticking on half_overlap_contact() (scheme.h). */
    static NewtonSets from_overlap(const Vector<double> &gap);
  };

  class NewtonSystem
  {
  public:
    /** @p c: the complementarity step the sets were made with. */
    NewtonSystem(Formulation &form, NewtonSets sets, double c);

    /**
     * @brief @p t <- the solution of the linearised problem, from the
     * iterate @p t with residual @p r; GMRES to @p tolerance relative to
     * the starting residual when @p relative, else to the displacements'
     * scale on the contact points.
     */
    void solve(SurfaceField &t, const SurfaceField &r, double tolerance, bool relative);

    /**
     * @brief The unknowns -> the traction field they stand for: E z, plus
     * the slip points' constant g n @p with_constant.
     */
    void expand(const Vector<double> &z, SurfaceField &t, bool with_constant) const;
    /** @brief L z: the linearised rows at the unknowns @p z. */
    void apply(const Vector<double> &z, Vector<double> &out) const;
    /** @brief z ~ L^{-1} q, from the form's approximate inverse. */
    void precondition(const Vector<double> &q, Vector<double> &z) const;

  private:
    Formulation       &form;
    const NewtonSets   sets;
    const double       c;
    const unsigned int n, n_components;
    std::vector<bool>  in_contact; ///< where the rows are

    /** The unknowns standing for @p t (its own values; t_N and m . t_T at a slip point). */
    Vector<double> unknowns_of(const SurfaceField &t) const;
    /** The rows of the residual @p r, plus the slip rows' own term at @p z. */
    void rows(const SurfaceField &r, const Vector<double> &z, Vector<double> &out) const;
    /** A row vector as the field it weighs (m s at a slip point's second row). */
    SurfaceField field_of_rows(const Vector<double> &q) const;
    double       tangent_m(unsigned int k, unsigned int j) const;
  };
} // namespace dualcontact
