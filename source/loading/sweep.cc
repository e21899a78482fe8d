#include <dualcontact/loading/parameters.h>
#include <dualcontact/loading/sweep.h>

#include <deal.II/base/utilities.h>

#include <cmath>

namespace dualcontact
{
  std::string SweepParameters::swept_entry() const
  {
    switch (quantity)
      {
        case SweepQuantity::depth:
          return "Loading/Depth";
        case SweepQuantity::force:
          return "Loading/Force";
        case SweepQuantity::longitudinal_creepage:
          return "Loading/Rolling/Longitudinal creepage";
        case SweepQuantity::lateral_creepage:
          return "Loading/Rolling/Lateral creepage";
        case SweepQuantity::spin_creepage:
          return "Loading/Rolling/Spin creepage";
        case SweepQuantity::none:
          break;
      }
    return "";
  }

  std::string SweepParameters::column() const
  {
    std::string name = sweep_quantity_choices.name(quantity);
    for (char &c : name)
      c = c == ' ' ? '_' : c;
    return name;
  }

  void SweepParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Sweep");
    prm.declare_entry("Quantity", "none", sweep_quantity_choices.pattern(),
                      "none: one load, as the entries above give it. Otherwise the "
                      "entry of Loading this run steps through, one point per value "
                      "of Values, each solved from the answer of the one before: "
                      "depth or force (Mode = depth or force; a load-displacement "
                      "curve), or a creepage of Rolling (a creep curve). Each point "
                      "is a row of sweep.csv and a step of fields.pvd; summary.json "
                      "holds the last point.");
    prm.declare_entry("Values", "", dealii::Patterns::Anything(),
                      "The values, comma-separated, in the units of the entry swept. "
                      "For the longitudinal creepage, 'free' is the point of free "
                      "rolling (the creepage at which F_x = 0, found).");
    prm.leave_subsection();
  }

  void SweepParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Sweep");
    quantity = sweep_quantity_choices.parse(prm.get("Quantity"));
    values.clear();
    for (const std::string &item : dealii::Utilities::split_string_list(prm.get("Values")))
      {
        SweepValue v;
        v.free_rolling = item == "free";
        if (!v.free_rolling)
          {
            std::size_t used = 0;
            try
              {
                v.value = std::stod(item, &used);
              }
            catch (const std::exception &)
              {
                used = 0;
              }
            require(used == item.size() && std::isfinite(v.value), locate, "Loading/Sweep/Values",
                    "'" + item + "' is not a number" +
                      (quantity == SweepQuantity::longitudinal_creepage ? " or 'free'" : ""));
          }
        values.push_back(v);
      }
    prm.leave_subsection();
    require(!active() || !values.empty(), locate, "Loading/Sweep/Values",
            "a sweep needs at least one value");
    require(active() || values.empty(), locate, "Loading/Sweep/Quantity",
            "Values are given, but no quantity to sweep (Quantity = none)");
  }

  void SweepParameters::check(const LoadingParameters &loading, const EntryLocator &locate) const
  {
    if (!active())
      return;
    const std::string entry = "Loading/Sweep/Quantity";
    const auto       &rolling = loading.rolling;
    for (const SweepValue &v : values)
      {
        require(!v.free_rolling || quantity == SweepQuantity::longitudinal_creepage, locate,
                "Loading/Sweep/Values", "'free' is a value of the longitudinal creepage only");
        if (v.free_rolling)
          continue;
        require(quantity != SweepQuantity::force || v.value > 0, locate, "Loading/Sweep/Values",
                "a force must be > 0");
        const bool creepage = quantity == SweepQuantity::longitudinal_creepage ||
                              quantity == SweepQuantity::lateral_creepage;
        require(!creepage || std::abs(v.value) < 1, locate, "Loading/Sweep/Values",
                "a creepage must lie in (-1, 1)");
      }
    require(quantity != SweepQuantity::depth || loading.mode == LoadingMode::depth, locate, entry,
            "a sweep over the depth needs Loading/Mode = depth");
    require(quantity != SweepQuantity::force || loading.mode == LoadingMode::force, locate, entry,
            "a sweep over the force needs Loading/Mode = force");
    const bool over_creepage = quantity != SweepQuantity::depth && quantity != SweepQuantity::force;
    require(!over_creepage || rolling.rolls(), locate, entry,
            "a sweep over a creepage needs a rolling scene (Loading/Rolling/Mode)");
    require(quantity != SweepQuantity::longitudinal_creepage || rolling.mode == RollingMode::creepage,
            locate, entry,
            "a sweep over the longitudinal creepage needs Loading/Rolling/Mode = creepage "
            "(a value 'free' in the list is the free-rolling point)");
    // The static tangential problem depends on its path: each point would
    // begin where the last one's shift left the stamp.
    require(!loading.has_tangential_shift(), locate, entry,
            "a sweep cannot be combined with a tangential shift: the static tangential problem "
            "depends on its loading path");
  }

  void apply_sweep_point(LoadingParameters &loading, const unsigned int point)
  {
    const SweepValue &v       = loading.sweep.values.at(point);
    auto             &rolling = loading.rolling;
    switch (loading.sweep.quantity)
      {
        case SweepQuantity::depth:
          loading.depth = v.value;
          break;
        case SweepQuantity::force:
          loading.force = v.value;
          break;
        case SweepQuantity::longitudinal_creepage:
          // Free rolling searches from the creepage before.
          rolling.mode = v.free_rolling ? RollingMode::free : RollingMode::creepage;
          if (!v.free_rolling)
            rolling.longitudinal_creepage = v.value;
          break;
        case SweepQuantity::lateral_creepage:
          rolling.lateral_creepage = v.value;
          break;
        case SweepQuantity::spin_creepage:
          rolling.spin_creepage = v.value;
          break;
        case SweepQuantity::none:
          break;
      }
  }
} // namespace dualcontact
