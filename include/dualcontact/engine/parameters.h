#pragma once

/**
 * @file
 * @brief The Body subsection: the half-space with its known Green's
 * function, or a finite body meshed with finite elements.
 */

#include <dualcontact/engine/fem/parameters.h>
#include <dualcontact/engine/halfspace/parameters.h>

#include <string>

namespace dualcontact
{
  enum class Engine
  {
    half_space,
    finite_element
  };

  struct BodyParameters
  {
    std::string             model; ///< "half-space" or a registered body shape
    Engine                  engine;
    HalfSpaceParameters     half_space;
    FiniteElementParameters fe;

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
