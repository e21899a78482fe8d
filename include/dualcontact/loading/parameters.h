#pragma once

/**
 * @file
 * @brief The Loading subsection: the stamp driven by its approach delta, or
 * by the total normal force (an outer loop on delta, loading/force_control.h),
 * then moved sideways (the static tangential problem) or rolled (loading/rolling.h).
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/loading/rolling.h>
#include <dualcontact/loading/sweep.h>

#include <deal.II/base/parameter_handler.h>

namespace dualcontact
{
  enum class LoadingMode
  {
    depth,
    force,
    mean_gap ///< the mean gap over a periodic half-space's period (an outer loop on delta)
  };
  inline const Choices<LoadingMode> loading_mode_choices{
    {{"depth", LoadingMode::depth}, {"force", LoadingMode::force}, {"mean gap", LoadingMode::mean_gap}}};

  struct LoadingParameters
  {
    LoadingMode  mode;
    double       depth; ///< delta: approach of the stamp [L]
    double       force; ///< total normal force, for mode = force [S L^2]
    double       mean_gap; ///< for mode = mean_gap [L]
    double       force_tolerance; ///< relative tolerance on the force (or the mean gap's closure)
    unsigned int max_load_steps; ///< outer iterations on delta
    double       tangential_shift[2]; ///< rigid tangential motion of the stamp after the normal load [L]
    unsigned int tangential_steps; ///< equal increments it is applied in
    RollingParameters rolling; ///< steady rolling after the normal load (subsection Rolling)
    SweepParameters   sweep; ///< a list of loads solved one after another (subsection Sweep)

    bool has_tangential_shift() const { return tangential_shift[0] != 0 || tangential_shift[1] != 0; }

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
