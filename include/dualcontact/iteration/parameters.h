#pragma once

/**
 * @file
 * @brief The Solver subsection: the step rho, the scheme, and the monitor's
 * stopping rule and divergence checks.
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace dualcontact
{
  enum class StepMeaning
  {
    absolute, ///< rho as given
    fraction_of_stable_limit ///< rho = value * (the scheme's stable limit)
  };
  inline const Choices<StepMeaning> step_meaning_choices{
    {{"absolute", StepMeaning::absolute},
     {"fraction of stable limit", StepMeaning::fraction_of_stable_limit}}};

  enum class StoppingRule
  {
    local, ///< max |p^{N+1} - p^N| < eps (the paper's choice)
    global_change, ///< ||p^{N+1} - p^N|| < eps
    global_norm_change ///< | ||p^{N+1}|| - ||p^N|| | < eps
  };
  inline const Choices<StoppingRule> stopping_rule_choices{
    {{"local", StoppingRule::local},
     {"global change", StoppingRule::global_change},
     {"global norm change", StoppingRule::global_norm_change}}};

  /** @brief Whether the active-set scheme on a finite body starts from the coarser meshes' answer. */
  enum class NestedStart
  {
    automatic, ///< in plane strain, where Hertz's first set is no estimate
    on,
    off
  };
  inline const Choices<NestedStart> nested_start_choices{
    {{"auto", NestedStart::automatic}, {"on", NestedStart::on}, {"off", NestedStart::off}}};

  /** @brief How the monitor compares its measure with eps. */
  struct MonitorSettings
  {
    StoppingRule stopping_rule = StoppingRule::local;
    double       tolerance     = 1e-6; ///< eps
    /** false: the rule's measure is compared with eps itself; true: with eps
     *  times the same measure of the pressure (max |p| for the local rule,
     *  ||p|| for the global ones). */
    bool         relative_tolerance = false;
    unsigned int max_iterations     = 1000;
    double       divergence_factor  = 1e6; ///< 0: the growth check is off
    unsigned int oscillation_window = 25; ///< 0: the oscillation check is off
  };

  struct SolverParameters
  {
    double          step_size; ///< rho, absolute or a fraction of the stable limit
    StepMeaning     step_meaning;
    double          initial_pressure; ///< magnitude of the uniform p^0 [S]
    std::string     scheme; ///< a registered scheme name ('automatic' is resolved by the scene)
    bool            scheme_is_automatic = false; ///< the scene chose the scheme (Solver/Scheme = automatic)
    MonitorSettings monitor;
    NestedStart     nested_start; ///< whether the active set starts from coarser meshes (app/nested_start.h)

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
