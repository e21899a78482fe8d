#pragma once

/**
 * @file
 * @brief The half-space grid's cell fields as a VTU file for ParaView.
 */

#include <dualcontact/engine/halfspace/surface_grid.h>

#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const std::vector<std::pair<std::string, const Vector<double> *>> &fields);
} // namespace dualcontact
