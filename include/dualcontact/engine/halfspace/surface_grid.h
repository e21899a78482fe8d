#pragma once

/**
 * @file
 * @brief The square grid on the half-space surface: M x M equal cells of side
 * h = l / M, centred on the stamp axis. Cell (i, j) has its centre at
 * x = -l/2 + (i + 1/2) h, y = -l/2 + (j + 1/2) h and index i + M j.
 */

#include <deal.II/base/point.h>
#include <deal.II/lac/vector.h>

namespace dualcontact
{
  using dealii::Point;
  using dealii::Vector;

  /** @brief Geometry of the half-space surface grid. */
  class SurfaceGrid
  {
  public:
    SurfaceGrid(double side, unsigned int cells_per_side);

    unsigned int cells_per_side() const { return m; }
    unsigned int n_cells() const { return m * m; }
    double       side() const { return l; }
    double       cell_size() const { return h; }
    double       cell_area() const { return h * h; }

    unsigned int index(unsigned int i, unsigned int j) const { return i + m * j; }
    Point<2>     centre(unsigned int cell) const;

    /**
     * @brief Value at (x, y) of the field that is @p values at the cell
     * centres, bilinearly interpolated (constant beyond the outer centres).
     * Used to read the centre point and the diameter of the grid whatever
     * the parity of M.
     */
    double sample(const Vector<double> &values, double x, double y) const;

  private:
    double       l;
    unsigned int m;
    double       h;
  };
} // namespace dualcontact
