#include <dualcontact/contact/law/friction_disc.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  void FrictionDisc::project(SurfaceField &x, const Vector<double> &bound) const
  {
    const FrictionBound disc = friction_bound();
    for (unsigned int k = 0; k < x.n_points(); ++k)
      {
        x(k, 0)              = std::min(x(k, 0), bound[k]);
        const double radius  = disc.at(-x(k, 0));
        const double tangent = std::hypot(x(k, 1), x(k, 2));
        if (tangent > radius)
          {
            const double scale = tangent > 0 ? radius / tangent : 0.;
            x(k, 1) *= scale;
            x(k, 2) *= scale;
          }
      }
  }

  ContactSets FrictionDisc::classify(const SurfaceState &state, const SurfaceField &trial,
                                     const std::vector<bool> &in_contact) const
  {
    const FrictionBound disc     = friction_bound();
    const SurfaceField &t        = state.traction;
    const bool          by_trial = trial.n_points() == t.n_points();
    ContactSets         sets(t.n_points());
    for (unsigned int k = 0; k < in_contact.size(); ++k)
      {
        if (!in_contact[k])
          {
            sets.separated.add_index(k);
            continue;
          }
        // On the disc's edge to rounding (the projection put it there), or
        // pushed off the disc by the next step: a converged iterate may sit
        // a tolerance inside the edge where it slips, but its slip then
        // points out of the disc.
        const double radius = (1 - 1e-9) * disc.at(-t(k, 0));
        const bool   slips  = std::hypot(t(k, 1), t(k, 2)) >= radius ||
                           (by_trial && std::hypot(trial(k, 1), trial(k, 2)) >= radius);
        (slips ? sets.slip : sets.stick).add_index(k);
      }
    for (auto *set : {&sets.separated, &sets.stick, &sets.slip})
      set->compress();
    return sets;
  }
} // namespace dualcontact
