#pragma once

/**
 * @file
 * @brief The Contact subsection: which iteration (primal or dual), which
 * non-penetration condition of (4.1), and which contact law.
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/contact/law/contact_law.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>

namespace dualcontact
{
  /** @brief Iterate on the pressure (Section 1) or on the normal displacement (Section 2). */
  enum class Algorithm
  {
    primal,
    dual
  };
  inline const Choices<Algorithm> algorithm_choices{
    {{"primal", Algorithm::primal}, {"dual", Algorithm::dual}}};

  /** @brief The two conditions of (4.1). */
  enum class Condition
  {
    normal_gap, ///< u_N <= delta_N along the body normal
    linearized ///< Psi + u . grad Psi >= 0
  };
  inline const Choices<Condition> condition_choices{
    {{"normal gap", Condition::normal_gap}, {"linearized", Condition::linearized}}};

  struct ContactParameters
  {
    Algorithm                         algorithm;
    Condition                         condition;
    std::string                       law_name;
    std::shared_ptr<const ContactLaw> law;

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace dualcontact
