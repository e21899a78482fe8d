#pragma once

/**
 * @file
 * @brief A FEM block's surface operator made as a scene makes it, from the
 * entries under Body/Finite element (a path such as "Block/Width" enters the
 * subsections), with G = 1 and nu = 0.3, for the FEM engine's unit tests.
 */

#include <dualcontact/engine/fem/surface_operator.h>
#include <dualcontact/parameters/scene.h>

#include <deal.II/base/utilities.h>

#include <iostream>
#include <memory>
#include <utility>
#include <vector>

namespace test
{
  using namespace dualcontact;

  /** The body with what it refers to: its parameters and its timer. */
  struct BlockBody
  {
    SceneParameters                        scene;
    dealii::TimerOutput                    timer{std::cout, dealii::TimerOutput::never,
                                                 dealii::TimerOutput::wall_times};
    std::unique_ptr<FemSurfaceOperator<3>> body;
  };

  inline std::unique_ptr<BlockBody>
  block_body(const std::vector<std::pair<std::string, std::string>> &entries)
  {
    ParameterHandler prm;
    SceneParameters::declare(prm);
    prm.enter_subsection("Body");
    prm.set("Model", "block");
    prm.enter_subsection("Finite element");
    for (const auto &[path, value] : entries)
      {
        const auto parts = dealii::Utilities::split_string_list(path, '/');
        for (unsigned i = 0; i + 1 < parts.size(); ++i)
          prm.enter_subsection(parts[i]);
        prm.set(parts.back(), value);
        for (unsigned i = 0; i + 1 < parts.size(); ++i)
          prm.leave_subsection();
      }
    prm.leave_subsection();
    prm.leave_subsection();
    auto made = std::make_unique<BlockBody>();
    made->scene.parse(prm, [](const std::string &e) { return e; });
    const auto        &fe     = made->scene.body.fe;
    const EntryLocator locate = [](const std::string &e) { return e; };
    made->body = std::make_unique<FemSurfaceOperator<3>>(fe, MeshContext{"", locate, fe.symmetry},
                                                         MPI_COMM_WORLD, 1., 0.3, made->timer);
    return made;
  }
} // namespace test
