#pragma once

/**
 * @file
 * @brief The half-space grid's cell fields as a VTK ImageData file (.vti)
 * for ParaView: the grid is structured, so its geometry is three numbers
 * (origin, spacing, extent) and each field is one binary array of cell
 * values, written straight from the solver's vectors.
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

  /**
   * @brief Writes @p fields (one value per cell) and @p vectors (three
   * components x1, x2, x3 per cell) on the grid, seen as the plane x3 = 0,
   * to @p path: whole or not at all (write_file_atomically). The arrays are
   * Float64, base64-encoded and uncompressed (VTK's inline binary form, so
   * that the file is text and every digit of the solution is kept).
   */
  void write_surface_vti(const std::string &path, const SurfaceGrid &grid,
                         const SurfaceScalarFields &fields, const SurfaceVectorFields &vectors = {});

  /** @brief Base64 of @p size bytes at @p data (RFC 4648, with padding). */
  std::string base64_encode(const unsigned char *data, std::size_t size);
} // namespace dualcontact
