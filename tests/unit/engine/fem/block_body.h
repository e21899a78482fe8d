#pragma once

/**
 * @file
 * @brief A FEM block's surface operator made as a scene makes it, from the
 * entries under Body/Finite element (a path such as "Block/Width" enters the
 * subsections), with G = 1 and nu = 0.3, for the FEM engine's unit tests.
 */

#include <dualcontact/engine/fem/surface_operator.h>
#include <dualcontact/parameters/scene.h>

#include "scene_entries.h"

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
    std::vector<std::pair<std::string, std::string>> full{{"Body/Model", "block"}};
    for (const auto &[path, value] : entries)
      full.emplace_back("Body/Finite element/" + path, value);
    auto made   = std::make_unique<BlockBody>();
    made->scene = scene_with(full);
    const auto        &fe     = made->scene.body.fe;
    const EntryLocator locate = [](const std::string &e) { return e; };
    made->body = std::make_unique<FemSurfaceOperator<3>>(fe, MeshContext{"", locate, fe.symmetry},
                                                         MPI_COMM_WORLD, 1., 0.3, made->timer);
    return made;
  }
} // namespace test
