#pragma once

/**
 * @file
 * @brief A sweep: one run through a list of loads — depths or forces (a
 * load-displacement curve), or creepages (a creep curve) — each point
 * solved from the last one's answer, on the one mesh and operator. The
 * subsection Loading/Sweep names the quantity and its values; each point
 * is the scene with that one entry changed.
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace dualcontact
{
  struct LoadingParameters;

  /** @brief The entry a sweep steps through. */
  enum class SweepQuantity
  {
    none,
    depth,
    force,
    longitudinal_creepage,
    lateral_creepage,
    spin_creepage
  };
  inline const Choices<SweepQuantity> sweep_quantity_choices{
    {{"none", SweepQuantity::none},
     {"depth", SweepQuantity::depth},
     {"force", SweepQuantity::force},
     {"longitudinal creepage", SweepQuantity::longitudinal_creepage},
     {"lateral creepage", SweepQuantity::lateral_creepage},
     {"spin creepage", SweepQuantity::spin_creepage}}};

  /** @brief One value of the list: a number, or free rolling (F_x = 0). */
  struct SweepValue
  {
    double value = 0;
    bool   free_rolling = false;
  };

  struct SweepParameters
  {
    SweepQuantity           quantity = SweepQuantity::none;
    std::vector<SweepValue> values;

    bool active() const { return quantity != SweepQuantity::none; }

    /** @brief The entry of Loading the sweep replaces, as "Loading/Depth". */
    std::string swept_entry() const;

    /**
     * @brief The summary key of the quantity the sweep steps through
     * ("depth", "longitudinal_creepage"; "force" is the target, beside
     * the total_force reached).
     */
    std::string column() const;

    /** @brief Subsection Loading/Sweep. */
    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);

    /** @brief The checks against the rest of Loading (called once both are read). */
    void check(const LoadingParameters &loading, const EntryLocator &locate) const;
  };

  /** @brief @p loading at point @p point of its sweep. */
  void apply_sweep_point(LoadingParameters &loading, unsigned int point);
} // namespace dualcontact
