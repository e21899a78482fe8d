#pragma once

/**
 * @file
 * @brief The scene: everything a parameter file says. Each subsection is
 * declared and parsed by the part of the library it configures (next to its
 * code); this file puts them together and checks what crosses subsections.
 * Units are those of the user's consistent system (length L, stress S);
 * see doc/conventions.md.
 */

#include <dualcontact/contact/parameters.h>
#include <dualcontact/engine/material.h>
#include <dualcontact/engine/parameters.h>
#include <dualcontact/iteration/parameters.h>
#include <dualcontact/loading/parameters.h>
#include <dualcontact/output/parameters.h>
#include <dualcontact/stamp/stamp.h>

#include <deal.II/base/parameter_handler.h>

namespace dualcontact
{
  using dealii::ParameterHandler;

  struct SceneParameters
  {
    BodyParameters     body;
    MaterialParameters material;
    StampParameters    stamp;
    LoadingParameters  loading;
    ContactParameters  contact;
    SolverParameters   solver;
    OutputParameters   output;

    static void declare(ParameterHandler &prm);

    /**
     * @brief Read the values and check what the patterns cannot (open
     * intervals, relations between entries). Errors are InputError naming
     * the place @p locate gives, and the entry.
     */
    void parse(ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
