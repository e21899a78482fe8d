#include <dualcontact/iteration/scheme.h>

#include <algorithm>

namespace dualcontact
{
  namespace
  {
    /**
     * The primal-dual active-set method (Hintermueller, Ito and Kunisch,
     * 2002), a semismooth Newton method for min 1/2 <x, Ax> - <x, b> over
     * x <= bound, in either form: each iterate is one solve of the contact
     * problem under a fixed contact set (Formulation::solve_at_bound: x at
     * its bound on the bound points, the residual zero on the others), and
     * the next set follows from that solve:
     *  - a bound point stays bound unless its residual pulls it off the
     *    bound (r > 0: a tensile pressure in the dual form, a penetration
     *    in the primal);
     *  - a free point becomes bound when the solve puts it past its bound
     *    (x > bound: a penetration in the dual form, a tensile pressure in
     *    the primal).
     * After an exact solve the usual rule, bind where -r + c (x - bound) > 0,
     * is this rule for any c > 0: no constant to choose. The first set is
     * the form's expected contact if it has one (the answer on a coarser
     * mesh, app/nested_start.h), else Hertz's estimate
     * (half_overlap_contact, iteration/scheme.h); the iteration ends when the set
     * repeats: the next solve is the last one again and the
     * change is zero. A new set is solved to 1e-3 of its load only (it has
     * only to find the next set; inexact Newton), and moves a point only by
     * more than that error; the set that repeats, and every set after it,
     * to the body's full accuracy. So does every set after the first move
     * of a point back to the side it left (see advance()). No
     * step size, no estimate; normal component only (frictionless),
     * symmetric forms.
     */
    class ActiveSet : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits()
      {
        SchemeTraits t;
        t.uses_step = false;
        t.handles_friction = false;
        t.residual_is_solved = true;
        t.starts_from_contact_set = true;
        return t;
      }

      ActiveSet()
        : Scheme(traits())
      {}

      bool   iterate_may_end() const override { return !last_loose; }

      void start(const SurfaceField &) override
      {
        at_bound.clear(), moved_before.clear();
        loose = true;
      }

      bool first_iterate(Formulation &form, SurfaceField &x, SurfaceField &r) override
      {
        const auto guess = form.take_expected_contact();
        at_bound         = form.at_bound_when(guess ? *guess : half_overlap_contact(form.gap_values()));
        moved_before.assign(at_bound.size(), false);
        solve(form, x, loose_tolerance);
        r = residual;
        return true;
      }

      void advance(Formulation &form, double, const SurfaceField &, SurfaceField &x) override
      {
        // After a loose solve a point changes side only by more than that
        // solve's error (its tolerance times the field's largest value): a
        // rim point within it would flip on the error alone, and flip back.
        // Such points are decided by the full-accuracy solve that follows
        // when no point moves.
        const Vector<double> &bound    = form.bound();
        const double          r_margin = last_loose ? loose_tolerance * max_normal(residual) : 0.;
        const double          x_margin = last_loose ? loose_tolerance * max_normal(solved) : 0.;
        std::vector<bool>     next(at_bound);
        for (unsigned int i = 0; i < next.size(); ++i)
          next[i] = at_bound[i] ? !(residual(i, 0) > r_margin) : solved(i, 0) > bound[i] + x_margin;
        // A point that moves back to the side it left: the sets have
        // reached the end game at the rim. There the step that binds a ring
        // of penetrating points overshoots by a few points, which the next
        // step frees, and the set after that is mostly the last one, so a
        // loose solve of it would only be repeated; or the sets cycle, a rim
        // point's side within a loose solve's error. The solves go to full
        // accuracy from here. Sets that still
        // cycle then differ at points with r and x - bound at round-off,
        // whose change the monitor reads as converged, or the method does
        // not converge on this problem, which the monitor's progress check
        // stops (it is a local Newton method).
        for (unsigned int i = 0; i < next.size(); ++i)
          if (next[i] != at_bound[i])
            {
              if (moved_before[i])
                loose = false;
              moved_before[i] = true;
            }
        // A new set is solved loosely: the step only has to find the next
        // one. The set that repeats is solved to the full accuracy, and
        // then once more, which costs nothing, so that the change the
        // driver measures is the solves' round-off.
        const bool moved = next != at_bound;
        at_bound         = next;
        solve(form, x, moved && loose ? loose_tolerance : 0.);
      }

      bool residual_by_linearity(SurfaceField &r) override
      {
        r = residual;
        return true;
      }

    private:
      std::vector<bool>              at_bound; ///< this step's set
      std::vector<bool>              moved_before; ///< the point has changed side in this run
      bool                           loose = true; ///< new sets solved loosely
      bool                           last_loose = false; ///< the last solve was a loose one
      SurfaceField                   solved, residual; ///< the last solve's x (not projected) and r

      /**
       * A new set's solve, relative to its load: loose enough to save most
       * of the CG iterations of a full solve, tight enough that the sets do
       * not cycle on the solve's error (doc/theory.md section 9).
       */
      static constexpr double loose_tolerance = 1e-3;

      static double max_normal(const SurfaceField &f) { return f.component(0).linfty_norm(); }

      /**
       * x <- the projection of the solve under at_bound, to @p tolerance
       * (0: the body's). After the first full-accuracy solve every set is
       * solved so: the sets that follow differ at a few rim points, and a
       * loose solve of one would only have to be repeated.
       */
      void solve(Formulation &form, SurfaceField &x, const double tolerance)
      {
        last_loose = tolerance > 0;
        loose      = loose && last_loose;
        form.solve_at_bound(at_bound, solved, residual, tolerance);
        x = solved;
        form.project(x);
      }
    };
  } // namespace

  void register_active_set(SchemeRegistry &registry)
  {
    registry.add({"active set",
                  "the primal-dual active-set (semismooth Newton) step: each "
                  "iteration solves the contact problem once with the contact set "
                  "held fixed (on a finite body one elastic solve, its matrix and "
                  "AMG kept across sets) and moves the set by the solve's pressure "
                  "and penetration; ends when the set repeats; no step estimate, "
                  "without friction",
                  [] { return std::make_unique<ActiveSet>(); },
                  {}}, ActiveSet::traits());
  }
} // namespace dualcontact
