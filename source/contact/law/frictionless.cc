#include <dualcontact/contact/law/contact_law.h>

#include <algorithm>

namespace dualcontact
{
  namespace
  {
    /**
     * No friction: the traction is normal (sigma_T = 0 in (2.2)), so only
     * the normal component is modelled and a point in contact slips freely.
     */
    class Frictionless : public ContactLaw
    {
    public:
      unsigned int n_components() const override { return 1; }

      void project(SurfaceField &x, const Vector<double> &bound) const override
      {
        for (unsigned int k = 0; k < x.n_points(); ++k)
          x(k, 0) = std::min(x(k, 0), bound[k]);
      }

      ContactSets classify(const SurfaceState &state, const SurfaceField &,
                           const std::vector<bool> &in_contact) const override
      {
        ContactSets sets(state.traction.n_points());
        for (unsigned int k = 0; k < in_contact.size(); ++k)
          (in_contact[k] ? sets.slip : sets.separated).add_index(k);
        sets.slip.compress();
        sets.separated.compress();
        return sets;
      }
    };
  } // namespace

  void register_frictionless(ContactLawRegistry &registry)
  {
    registry.add({"frictionless",
                  "no tangential traction (the paper's Sections 1-2), normal "
                  "unknowns only",
                  [](dealii::ParameterHandler &) { return std::make_unique<Frictionless>(); },
                  {}});
  }
} // namespace dualcontact
