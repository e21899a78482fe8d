#include <dualcontact/iteration/scheme.h>

#include <stdexcept>

namespace dualcontact
{
  namespace
  {
    /**
     * Projected conjugate gradients (Polonsky and Keer, 1999), written for
     * either form: minimise 1/2 <x, Ax> - <x, b> over x <= bound, where
     * r = Ax - b is the form's residual and A its linear part (the compliance
     * for the primal form, the stiffness for the dual). The inner product is
     * the area-weighted <a, b> = sum_k A_k a_k b_k, in which both surface maps
     * are self-adjoint (on a finite-element surface the nodal areas differ,
     * and the plain dot product would make A unsymmetric and CG stall).
     *
     * The free points (x below its bound: in contact for the primal form,
     * separated for the dual) take a conjugate-gradient step with the exact
     * line minimum along the direction; the step is projected onto the bound;
     * a bound point whose residual pulls it off the bound is freed by a
     * gradient step of the same length, and the conjugacy restarts; so
     * does it when the projection has bent the direction so far that it no
     * longer descends (a zero step would read as convergence). Each
     * iteration applies A to the direction for the line minimum; when the
     * step was neither cut by the bound nor joined by freed points, the new
     * residual is r + tau A d and the driver's evaluation is skipped, so
     * once the contact set has settled an iteration costs one application,
     * not two (Polonsky and Keer update their gap the same way). No step
     * estimate is needed. Normal component only (frictionless).
     *
     * Preconditioned, the direction follows z = P g instead of g, P the
     * body's approximate inverse of A cut to the free points, and beta is
     * <g, z>'s ratio. CG's count grows like the square root of the
     * condition number of A on the free set, which is about 1.64 M for
     * [B] (benchmarks/stability/spectrum.md); the circulant inverse leaves one
     * near log M, so the count stays nearly flat (doc/theory.md sections 6
     * and 7). It costs one approximate-inverse application per iteration.
     */
    class ConjugateGradient : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits(const bool preconditioned)
      {
        SchemeTraits t;
        t.uses_step            = false;
        t.handles_friction     = false;
        t.needs_preconditioner = preconditioned;
        return t;
      }

      explicit ConjugateGradient(const bool preconditioned)
        : Scheme(traits(preconditioned))
        , preconditioned(preconditioned)
      {}

      void start(const SurfaceField &x) override
      {
        direction.reinit(x.n_points(), x.n_components());
        previous_norm = 1;
        conjugate = exact_step = false;
      }

      void advance(Formulation &form, double, const SurfaceField &r, SurfaceField &x) override
      {
        const Vector<double> &bound = form.bound(), &w = form.point_areas();
        const Vector<double> &v = x.values(), &g = r.values();
        auto free = [&](const unsigned int i) { return v[i] < bound[i]; };
        // z: the gradient, preconditioned on the free points (only those are read).
        if (preconditioned)
          preconditioned_gradient(form, r, free);
        const Vector<double> &z = preconditioned ? search.values() : g;
        // The direction on the free points, conjugate to the last one.
        double norm = 0;
        for (unsigned int i = 0; i < v.size(); ++i)
          norm += free(i) ? w[i] * g[i] * z[i] : 0.;
        const double beta = conjugate && previous_norm > 0 ? norm / previous_norm : 0.;
        Vector<double> &d = direction.values();
        for (unsigned int i = 0; i < v.size(); ++i)
          d[i] = free(i) ? -z[i] + beta * d[i] : 0.;
        previous_norm = norm;
        double tau    = line_minimum(form, g, free);
        if (!(tau > 0) && beta > 0)
          {
            // The projection broke the conjugacy so far that the direction
            // no longer descends: restart from (preconditioned) steepest descent.
            for (unsigned int i = 0; i < v.size(); ++i)
              d[i] = free(i) ? -z[i] : 0.;
            tau = line_minimum(form, g, free);
          }
        // A point pulled off the bound steps along -g; preconditioned, g is
        // scaled to z's size (P's mean gain on the free points), so that the
        // step has the units of x.
        double pull_scale = 1;
        if (!(tau > 0))
          {
            // Nothing free to step on (no contact at all in the primal form):
            // a gradient step on the free points and the bound points the
            // residual pulls in.
            const auto moves = [&](const unsigned int i) { return free(i) || g[i] > 0; };
            for (unsigned int i = 0; i < v.size(); ++i)
              d[i] = moves(i) ? -g[i] : 0.;
            tau = line_minimum(form, g, moves);
          }
        else if (preconditioned)
          {
            double plain = 0;
            for (unsigned int i = 0; i < v.size(); ++i)
              plain += free(i) ? w[i] * g[i] * g[i] : 0.;
            pull_scale = plain > 0 ? norm / plain : 1.;
          }
        x.values().add(tau, d);
        unprojected = x;
        form.project(x);
        // Bound points whose residual pulls them back into the admissible
        // set are freed by a gradient step of the same length; the
        // conjugacy restarts then.
        conjugate = true;
        for (unsigned int i = 0; i < v.size(); ++i)
          if (!free(i) && g[i] > 0)
            {
              x.values()[i] -= tau * pull_scale * g[i];
              conjugate = false;
            }
        form.project(x);
        // x moved by exactly tau d when nothing was cut or freed.
        step_length = tau;
        exact_step  = conjugate && x.values() == unprojected.values();
      }

      bool residual_by_linearity(SurfaceField &r) override
      {
        if (!exact_step)
          return false;
        r.values().add(step_length, image.values());
        return true;
      }

    private:
      /**
       * search = the residual cut to the free points, mapped by the form's
       * approximate inverse and cut again: z = R P R^T g keeps P's symmetry
       * on the free set.
       */
      template <typename Predicate>
      void preconditioned_gradient(Formulation &form, const SurfaceField &r, const Predicate &free)
      {
        cut = r;
        for (unsigned int i = 0; i < cut.values().size(); ++i)
          if (!free(i))
            cut.values()[i] = 0;
        if (!form.precondition(cut, search))
          throw std::logic_error("preconditioned conjugate gradients on a body without a "
                                 "preconditioner (the scene check should have refused it)");
        for (unsigned int i = 0; i < search.values().size(); ++i)
          if (!free(i))
            search.values()[i] = 0;
      }

      /** tau minimising the quadratic along the direction, over the points @p on. */
      template <typename Predicate>
      double line_minimum(Formulation &form, const Vector<double> &g, const Predicate &on)
      {
        form.apply_linear(direction, image);
        const Vector<double> &d = direction.values(), &q = image.values(), &w = form.point_areas();
        double                along = 0, curvature = 0;
        for (unsigned int i = 0; i < d.size(); ++i)
          if (on(i))
            along -= w[i] * g[i] * d[i], curvature += w[i] * q[i] * d[i];
        return curvature > 0 ? along / curvature : 0.;
      }

      const bool   preconditioned;
      SurfaceField direction, image, cut, search, unprojected;
      double       previous_norm = 1, step_length = 0;
      bool         conjugate = false, exact_step = false;
    };
  } // namespace

  void register_conjugate_gradient(SchemeRegistry &registry)
  {
    registry.add({"conjugate gradient",
                  "projected conjugate gradients after Polonsky and Keer: a "
                  "conjugate step with the exact line minimum on the free points, "
                  "no step estimate, one operator application per iteration once "
                  "the contact set has settled (two while it changes), without friction",
                  [] { return std::make_unique<ConjugateGradient>(false); },
                  {}},
                 ConjugateGradient::traits(false));
    registry.add({"preconditioned conjugate gradient",
                  "the same, the gradient mapped by the body's known approximate "
                  "inverse: on the half-space [B]'s circulant inverse (primal) or [B] "
                  "(dual), on a finite 3D body's dual the half-space's compliance on "
                  "S_c; iterations nearly flat in the mesh, without friction",
                  [] { return std::make_unique<ConjugateGradient>(true); },
                  {}},
                 ConjugateGradient::traits(true));
  }
} // namespace dualcontact
