#include <dualcontact/contact/law/contact_law.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  namespace
  {
    /**
     * Coulomb friction (the paper's Section 4, example 2): the tangential
     * traction lies in the disc |sigma_T| <= f |sigma_N|. The projection is
     * (1.3) for the normal component and (4.5) for the tangential ones: a
     * tangential traction inside the disc stays, one outside is brought back
     * to the disc's edge along its own direction. A point in contact whose
     * tangential traction is on the edge, or would be put there by the next
     * projected step, slips; one inside sticks.
     */
    class Coulomb : public ContactLaw
    {
    public:
      explicit Coulomb(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Coulomb");
        f = prm.get_double("Friction coefficient");
        prm.leave_subsection();
      }

      static void declare(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Coulomb");
        prm.declare_entry("Friction coefficient", "0.1", dealii::Patterns::Double(0),
                          "[-] f of the friction disc |sigma_T| <= f |sigma_N|, >= 0 "
                          "(the paper's example 2 uses 0.1).");
        prm.leave_subsection();
      }

      unsigned int n_components() const override { return 3; }
      double       friction_coefficient() const override { return f; }

      void project(SurfaceField &x, const Vector<double> &bound) const override
      {
        for (unsigned int k = 0; k < x.n_points(); ++k)
          {
            x(k, 0)              = std::min(x(k, 0), bound[k]);
            const double radius  = f * std::abs(std::min(x(k, 0), 0.));
            const double tangent = std::hypot(x(k, 1), x(k, 2));
            if (tangent > radius)
              {
                const double scale = tangent > 0 ? radius / tangent : 0.;
                x(k, 1) *= scale;
                x(k, 2) *= scale;
              }
          }
      }

      ContactSets classify(const SurfaceState &state, const SurfaceField &trial,
                           const std::vector<bool> &in_contact) const override
      {
        const SurfaceField &t = state.traction;
        const bool          by_trial = trial.n_points() == t.n_points();
        ContactSets         sets(t.n_points());
        for (unsigned int k = 0; k < in_contact.size(); ++k)
          {
            if (!in_contact[k])
              {
                sets.separated.add_index(k);
                continue;
              }
            // On the disc's edge to rounding (the projection put it there),
            // or pushed off the disc by the next step: a converged iterate
            // may sit a tolerance inside the edge where it slips, but its
            // slip then points out of the disc.
            const double radius = (1 - 1e-9) * f * std::abs(t(k, 0));
            const bool   slips  = std::hypot(t(k, 1), t(k, 2)) >= radius ||
                               (by_trial && std::hypot(trial(k, 1), trial(k, 2)) >= radius);
            (slips ? sets.slip : sets.stick).add_index(k);
          }
        for (auto *set : {&sets.separated, &sets.stick, &sets.slip})
          set->compress();
        return sets;
      }

    private:
      double f;
    };
  } // namespace

  void register_coulomb(ContactLawRegistry &registry)
  {
    registry.add({"coulomb",
                  "Coulomb friction, |sigma_T| <= f |sigma_N| (Section 4, example 2), "
                  "normal and tangential unknowns solved together with the "
                  "(1 - 2 nu) coupling, on the primal form of either engine",
                  [](dealii::ParameterHandler &prm) { return std::make_unique<Coulomb>(prm); },
                  Coulomb::declare});
  }
} // namespace dualcontact
