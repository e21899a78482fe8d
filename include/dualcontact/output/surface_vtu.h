#pragma once

/**
 * @file
 * @brief The half-space grid's cell fields as a VTU file for ParaView:
 * scalar fields, and vector fields of three components (x1, x2, x3).
 */

#include <dualcontact/engine/halfspace/surface_grid.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  using SurfaceScalarFields = std::vector<std::pair<std::string, const Vector<double> *>>;
  using SurfaceVectorFields =
    std::vector<std::pair<std::string, std::array<const Vector<double> *, 3>>>;

  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const SurfaceScalarFields &fields, const SurfaceVectorFields &vectors = {});
} // namespace dualcontact
