#include <dualcontact/contact/formulation.h>

#include <algorithm>
#include <stdexcept>

namespace dualcontact
{
  Formulation::Formulation(SurfaceOperator &body, const ContactLaw &law,
                           const Vector<double> &gap)
    : surface(body)
    , law(law)
    , gap(gap)
    , tangential_target(law.n_components() > 1 ? gap.size() : 0, law.n_components()) // read for j >= 1 only
  {}

  void Formulation::classify(const std::vector<bool> &in_contact, const SurfaceField &r)
  {
    SurfaceField trial;
    if (step > 0 && law.n_components() > 1 && r.n_points() == current.traction.n_points())
      {
        trial = current.traction;
        trial.values().add(-step, r.values());
      }
    current.sets = law.classify(current, trial, in_contact);
  }

  namespace
  {
    /** Iterate on the traction, (1.3). */
    class Primal : public Formulation
    {
    public:
      Primal(SurfaceOperator &body, const ContactLaw &law, const Vector<double> &gap)
        : Formulation(body, law, gap)
        , zero(gap.size())
      {}

      void initial_iterate(const double pressure, SurfaceField &x) const override
      {
        x.reinit(n_points(), n_components());
        for (unsigned int k = 0; k < n_points(); ++k)
          x(k, 0) = -pressure; // the paper's p^0 = 1, compressive
      }

      void evaluate(const SurfaceField &p, SurfaceField &r) override
      {
        current.traction = p;
        surface.compliance(p, current.displacement);
        if (target_rule)
          tangential_target = target_rule(current);
        r = current.displacement;
        for (unsigned int k = 0; k < n_points(); ++k)
          {
            r(k, 0) -= gap[k];
            for (unsigned int j = 1; j < p.n_components(); ++j)
              r(k, j) -= tangential_target(k, j);
          }
        classify_by_pressure(p, r);
      }

      void accept_residual(const SurfaceField &p, const SurfaceField &r) override
      {
        if (target_rule)
          throw std::logic_error("a residual by linearity under a target rule (r is not affine in x)");
        current.traction     = p;
        current.displacement = r;
        for (unsigned int k = 0; k < n_points(); ++k)
          {
            current.displacement(k, 0) += gap[k];
            for (unsigned int j = 1; j < p.n_components(); ++j)
              current.displacement(k, j) += tangential_target(k, j);
          }
        classify_by_pressure(p, r);
      }

      void apply_linear(const SurfaceField &v, SurfaceField &out) override
      {
        DirectionImage image(surface);
        surface.compliance(v, out);
      }

      bool precondition(const SurfaceField &r, SurfaceField &z) override
      {
        return surface.approximate_stiffness(r, z);
      }

      void apply_residual_linear(const SurfaceField &v, SurfaceField &out) override
      {
        surface.compliance(v, out);
        if (!target_rule)
          return;
        // The rule is affine in the displacement: its linear part is the
        // rule at this displacement less the rule at none.
        SurfaceState moved, still;
        moved.displacement = out;
        still.displacement.reinit(out.n_points(), out.n_components());
        const SurfaceField at_v = target_rule(moved), at_zero = target_rule(still);
        for (unsigned int k = 0; k < n_points(); ++k)
          for (unsigned int j = 1; j < out.n_components(); ++j)
            out(k, j) -= at_v(k, j) - at_zero(k, j);
      }

      bool precondition_residual(const SurfaceField &r, SurfaceField &z,
                                 const std::vector<bool> &kept) override
      {
        if (!target_rule)
          return surface.approximate_stiffness(r, z);
        if (!target_inverse)
          return false;
        SurfaceField undone = target_inverse(r);
        for (unsigned int k = 0; k < n_points(); ++k)
          if (!kept[k])
            for (unsigned int j = 0; j < undone.n_components(); ++j)
              undone(k, j) = 0;
        return surface.approximate_stiffness(undone, z);
      }

      std::vector<bool> at_bound_when(const std::vector<bool> &in_contact) const override
      {
        std::vector<bool> out(in_contact.size()); // p = 0 where out of contact
        for (unsigned int k = 0; k < out.size(); ++k)
          out[k] = !in_contact[k];
        return out;
      }

      void solve_at_bound(const std::vector<bool> &at_bound, SurfaceField &p, SurfaceField &r,
                          const double relative_tolerance) override
      {
        // at_bound_when is its own inverse here: the held points are the
        // ones not at the bound.
        surface.solve_with_contact_set(at_bound_when(at_bound), gap, p, r, relative_tolerance);
        for (unsigned int k = 0; k < n_points(); ++k)
          r(k, 0) -= gap[k];
      }

    private:
      Vector<double>        zero;
      const Vector<double> &normal_bound() const override { return zero; }

      /** In contact where the normal traction is compressive. */
      void classify_by_pressure(const SurfaceField &p, const SurfaceField &r)
      {
        std::vector<bool> in_contact(n_points());
        for (unsigned int k = 0; k < n_points(); ++k)
          in_contact[k] = p(k, 0) < 0;
        classify(in_contact, r);
      }
    };

    /** Iterate on the displacement, (2.4). */
    class Dual : public Formulation
    {
    public:
      using Formulation::Formulation;

      void initial_iterate(double, SurfaceField &x) const override
      {
        // The stamp's own surface where it overlaps the undeformed body, zero
        // elsewhere: admissible, and it needs no solve (nor the primal system).
        x.reinit(n_points(), n_components());
        for (unsigned int k = 0; k < n_points(); ++k)
          x(k, 0) = std::min(gap[k], 0.);
      }

      void evaluate(const SurfaceField &w, SurfaceField &r) override
      {
        if (warm_start.n_points() != w.n_points())
          warm_start.reinit(w.n_points(), w.n_components());
        surface.stiffness(w, warm_start);
        r = warm_start;
        accept_residual(w, r);
      }

      void accept_residual(const SurfaceField &w, const SurfaceField &r) override
      {
        current.displacement = w;
        current.traction     = r;
        warm_start           = r; // the next evaluation's start
        std::vector<bool> in_contact(n_points());
        for (unsigned int k = 0; k < n_points(); ++k)
          in_contact[k] = w(k, 0) >= gap[k];
        classify(in_contact, SurfaceField()); // no friction on the dual form
      }

      void apply_linear(const SurfaceField &v, SurfaceField &out) override
      {
        out.reinit(v.n_points(), v.n_components());
        DirectionImage image(surface);
        surface.stiffness(v, out);
      }

      bool precondition(const SurfaceField &r, SurfaceField &z) override
      {
        return surface.approximate_compliance(r, z);
      }

      void apply_residual_linear(const SurfaceField &v, SurfaceField &out) override
      {
        apply_linear(v, out);
      }

      bool precondition_residual(const SurfaceField &r, SurfaceField &z,
                                 const std::vector<bool> &) override
      {
        return precondition(r, z);
      }

      std::vector<bool> at_bound_when(const std::vector<bool> &in_contact) const override
      {
        return in_contact; // u_N = g where in contact
      }

      void solve_at_bound(const std::vector<bool> &at_bound, SurfaceField &w, SurfaceField &r,
                          const double relative_tolerance) override
      {
        surface.solve_with_contact_set(at_bound, gap, r, w, relative_tolerance);
        // Held exactly: an iterative solve leaves w a round-off below g,
        // and the point would read as out of contact.
        for (unsigned int k = 0; k < n_points(); ++k)
          if (at_bound[k])
            w(k, 0) = gap[k];
      }

    private:
      SurfaceField          warm_start;
      const Vector<double> &normal_bound() const override { return gap; }
    };
  } // namespace

  std::unique_ptr<Formulation> make_formulation(const Algorithm algorithm, SurfaceOperator &body,
                                                const ContactLaw &law, const Vector<double> &gap)
  {
    if (algorithm == Algorithm::dual)
      return std::make_unique<Dual>(body, law, gap);
    return std::make_unique<Primal>(body, law, gap);
  }
} // namespace dualcontact
