#pragma once

/**
 * @file
 * @brief A scene made from a few entries, each a full path such as
 * "Body/Finite element/Degree" (the rest at their defaults), for the FEM
 * engine's unit tests.
 */

#include <dualcontact/parameters/scene.h>

#include <deal.II/base/utilities.h>

#include <string>
#include <utility>
#include <vector>

namespace test
{
  inline dualcontact::SceneParameters
  scene_with(const std::vector<std::pair<std::string, std::string>> &entries)
  {
    dealii::ParameterHandler prm;
    dualcontact::SceneParameters::declare(prm);
    for (const auto &[path, value] : entries)
      {
        const auto parts = dealii::Utilities::split_string_list(path, '/');
        for (unsigned i = 0; i + 1 < parts.size(); ++i)
          prm.enter_subsection(parts[i]);
        prm.set(parts.back(), value);
        for (unsigned i = 0; i + 1 < parts.size(); ++i)
          prm.leave_subsection();
      }
    dualcontact::SceneParameters scene;
    scene.parse(prm, [](const std::string &e) { return e; });
    return scene;
  }
} // namespace test
