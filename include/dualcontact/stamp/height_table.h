#pragma once

/**
 * @file
 * @brief A stamp given by a table of heights: what Stamp/Shape = height map
 * reads from a file and Stamp/Shape = random surface generates.
 */

#include <dualcontact/stamp/stamp.h>

#include <memory>
#include <string>
#include <vector>

namespace dualcontact
{
  /** @brief Heights on an nx x ny grid of cell centres, row by row (x fastest): values[j * nx + i]. */
  struct HeightTable
  {
    unsigned int        nx = 0, ny = 0;
    std::vector<double> values;
  };

  /**
   * @brief The stamp whose heights are @p table at the centres of equal
   * cells tiling a rectangle @p size_x by @p size_y centred on the axis,
   * row j at x2 = -size_y/2 + (j + 1/2) size_y/ny: the half-space grid's own
   * layout, so a table made on that grid is taken as it is. Between centres
   * the height is bilinear, beyond the outer ones constant; beyond the
   * rectangle the stamp is out of reach. Heights count from the table's
   * lowest value, the stamp's lowest point. @p defining_entry: the entry
   * that a message about the stamp names.
   */
  std::unique_ptr<Stamp> make_height_table_stamp(HeightTable table, double size_x, double size_y,
                                                 const std::string &defining_entry);
} // namespace dualcontact
