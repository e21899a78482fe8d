#include <dualcontact/loading/parameters.h>

namespace dualcontact
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void LoadingParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Loading");
    prm.declare_entry("Mode", "depth", loading_mode_choices.pattern(),
                      "depth: prescribe the approach delta of the stamp; "
                      "force: prescribe the total normal force and find delta "
                      "by an outer iteration; mean gap: prescribe the mean gap "
                      "over the period of a periodic half-space, delta found "
                      "likewise (doc/halfspace.md).");
    prm.declare_entry("Depth", "0.1627", Double(-Double::max_double_value),
                      "[L] delta: how far the stamp is pushed into the body "
                      "beyond first touch (Mode = depth; the start of the outer "
                      "iteration for Mode = force). A stamp that does not reach "
                      "the surface (delta <= 0) gives zero contact.");
    prm.declare_entry("Force", "0.25", Double(0),
                      "[S L^2] Total normal force on the stamp (Mode = force), "
                      "a positive magnitude.");
    prm.declare_entry("Mean gap", "0.001", Double(0),
                      "[L] The mean of the deformed gap over the period (Mode = "
                      "mean gap, on Body/Half-space/Boundary = periodic), > 0: zero "
                      "is full contact, reached at any load beyond its onset.");
    prm.declare_entry("Force tolerance", "1e-4", Double(0, 1),
                      "[-] Relative tolerance on the total force (Mode = force); "
                      "with Mode = mean gap, on the closure, the mean gap before "
                      "contact less the mean gap.");
    prm.declare_entry("Maximum load steps", "50", Integer(1, 10000),
                      "[-] Cap on the outer iterations on delta (Mode = force or mean gap).");
    for (const char *axis : {"x1", "x2"})
      prm.declare_entry(std::string("Tangential shift ") + axis, "0",
                        Double(-Double::max_double_value),
                        std::string("[L] After the normal load, the stamp moves rigidly by "
                                    "this much along ") +
                          axis +
                          " (the static tangential problem of Cattaneo and "
                          "Mindlin); needs a contact law with friction.");
    prm.declare_entry("Tangential steps", "1", Integer(1, 100000),
                      "[-] Equal increments the tangential shift is applied in. With "
                      "friction the answer depends on the path: within each step a "
                      "sticking point moves with the stamp, a slipping one carries "
                      "the friction bound.");
    RollingParameters::declare(prm);
    SweepParameters::declare(prm);
    prm.leave_subsection();
  }

  void LoadingParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Loading");
    mode            = loading_mode_choices.parse(prm.get("Mode"));
    depth           = prm.get_double("Depth");
    force           = prm.get_double("Force");
    mean_gap        = prm.get_double("Mean gap");
    force_tolerance = prm.get_double("Force tolerance");
    max_load_steps  = prm.get_integer("Maximum load steps");
    tangential_shift[0] = prm.get_double("Tangential shift x1");
    tangential_shift[1] = prm.get_double("Tangential shift x2");
    tangential_steps    = prm.get_integer("Tangential steps");
    rolling.parse(prm, locate);
    sweep.parse(prm, locate);
    prm.leave_subsection();
    require(mode != LoadingMode::force || force > 0, locate, "Loading/Force",
            "must be > 0 when Mode = force");
    require(mode == LoadingMode::depth || force_tolerance > 0, locate, "Loading/Force tolerance",
            "must be > 0 when Mode = " + loading_mode_choices.name(mode));
    require(mode != LoadingMode::mean_gap || mean_gap > 0, locate, "Loading/Mean gap",
            "must be > 0 when Mode = mean gap (0 is full contact, which any load beyond its onset "
            "gives: prescribe the force instead)");
    sweep.check(*this, locate);
  }
} // namespace dualcontact
