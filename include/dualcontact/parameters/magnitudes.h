#pragma once

/**
 * @file
 * @brief The range of numbers a scene may hold. The formulas square and
 * multiply the inputs (a pressure times an area, a modulus times a length
 * squared), and a double carries magnitudes from about 1e-308 to 1e308: a
 * number outside [1e-30, 1e30] (zero aside) would underflow to a subnormal
 * or overflow somewhere on the way, and the answer would be wrong without a
 * sign of it. No unit system a contact problem is written in needs more.
 */

#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <set>
#include <string>

namespace dualcontact
{
  /** @brief The largest magnitude a number in a scene may have. */
  constexpr double largest_scene_number = 1e30;

  /** @brief The smallest non-zero magnitude a number in a scene may have. */
  constexpr double smallest_scene_number = 1e-30;

  /**
   * @brief Every entry of @p prm among @p paths ("Subsection/Entry") whose
   * value is one number (a list or an expression is not) must be finite and
   * 0 or within [smallest_scene_number, largest_scene_number] in magnitude;
   * throws an InputError naming the first that is not, where @p locate says.
   */
  void check_number_magnitudes(dealii::ParameterHandler &prm, const std::set<std::string> &paths,
                               const EntryLocator &locate);
} // namespace dualcontact
