#include <dualcontact/iteration/newton_system.h>
#include <dualcontact/iteration/scheme.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  namespace
  {
    /**
     * The semismooth Newton step for contact with Coulomb friction, on the
     * primal form (Alart and Curnier's augmented Lagrangian, 1991, in the
     * primal-dual active-set reading of Hueber, Stadler and Wohlmuth,
     * 2008). The answer is the fixed point t = P(y), y = t - c r(t), of the
     * paper's projected step with a step c made from the body's own
     * compliance; each Newton step sorts the points by y of the current
     * iterate into separated, stick and slip, and solves the problem
     * linearised on those sets (NewtonSystem) by GMRES. It ends when the
     * sets repeat: the last solve, to full accuracy, is the answer.
     * doc/theory.md section 11 says why this form and not another.
     */
    class SemismoothNewton : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits()
      {
        SchemeTraits t;
        t.uses_step = false;
        t.handles_unsymmetric = true;
        t.handles_dual = false;
        t.values_per_point = 165; // GMRES's Krylov basis of 60 and its work vectors
        return t;
      }

      SemismoothNewton()
        : Scheme(traits())
      {}

      bool   iterate_may_end() const override { return !last_loose; }

      void start(const SurfaceField &) override
      {
        steps      = 0;
        last_loose = false;
        previous.clear();
      }

      void advance(Formulation &form, double, const SurfaceField &r, SurfaceField &x) override
      {
        if (complementarity_step == 0)
          complementarity_step = own_stiffness(form);
        NewtonSets sets = ++steps == 1 && uninformed(x) ?
                            NewtonSets::from_overlap(form.gap_values()) :
                            NewtonSets::from_iterate(x, r, complementarity_step,
                                                     form.friction_bound());
        // A new set is solved loosely (it has only to find the next one);
        // the set that repeats, to full accuracy, and then once more.
        const bool repeated = sets.status == previous;
        previous            = sets.status;
        last_loose          = !repeated;
        NewtonSystem system(form, std::move(sets), complementarity_step);
        system.solve(x, r, repeated ? tight_tolerance : loose_tolerance, !repeated);
        form.project(x);
      }


    private:
      double                   complementarity_step = 0; ///< c, fixed per body
      unsigned int             steps                = 0;
      bool                     last_loose           = false;
      std::vector<PointStatus> previous;

      /**
       * A new set's GMRES, relative to its starting residual: the step has
       * only to find the next set, and a looser solve moves the sets no
       * differently.
       */
      static constexpr double loose_tolerance = 1e-2;
      static constexpr double tight_tolerance = 1e-10; ///< the repeated set's
      /** c in units of one point's own stiffness (own_stiffness()). */
      static constexpr double step_scale = 1e-3;

      /**
       * c = step_scale / (the normal compliance of the point deepest in the
       * overlap). Any c > 0 has the same answer, and after an exact solve
       * the normal sets and a stick point's do not depend on c (there r = 0,
       * or t = 0); a slip point goes back to stick where its slip turns
       * against its traction, which a small c reads as the sign of n . r_T
       * and a large one as the size of r_T; at c of one point's own
       * stiffness the slip directions flip from step to step.
       */
      static double own_stiffness(Formulation &form)
      {
        const Vector<double> &gap     = form.gap_values();
        const unsigned int    deepest = std::min_element(gap.begin(), gap.end()) - gap.begin();
        SurfaceField          unit(form.n_points(), form.n_components()), u;
        unit(deepest, 0) = 1;
        form.apply_residual_linear(unit, u);
        return u(deepest, 0) > 0 ? step_scale / u(deepest, 0) : 1.;
      }

      /**
       * The primal form's x^0, a uniform pressure with no tangential
       * traction, says nothing of where contact is: the first sets are then
       * the overlap's (NewtonSets::from_overlap). A state carried from an
       * earlier run (a load step) is used as it is.
       */
      static bool uninformed(const SurfaceField &x)
      {
        const Vector<double> normal = x.component(0);
        for (unsigned int k = 0; k < normal.size(); ++k)
          if (normal[k] != normal[0])
            return false;
        for (unsigned int j = 1; j < x.n_components(); ++j)
          if (x.component(j).linfty_norm() != 0)
            return false;
        return true;
      }
    };
  } // namespace

  void register_semismooth_newton(SchemeRegistry &registry)
  {
    registry.add({"semismooth newton",
                  "the semismooth Newton step for Coulomb friction (Alart-Curnier, "
                  "in active-set form): each iteration sorts the points into "
                  "separated, stick and slip and solves the problem linearised on "
                  "those sets by GMRES, preconditioned by [B]'s circulant inverse on "
                  "the half-space and by the diagonal on a finite body; ends when the "
                  "sets repeat; no step estimate; primal form, with or without "
                  "friction, steady rolling included",
                  [] { return std::make_unique<SemismoothNewton>(); },
                  {}}, SemismoothNewton::traits());
  }
} // namespace dualcontact
