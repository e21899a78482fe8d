#include <dualcontact/engine/halfspace/surface_grid.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  SurfaceGrid::SurfaceGrid(const double side, const unsigned int cells_per_side)
    : l(side)
    , m(cells_per_side)
    , h(side / cells_per_side)
  {}

  Point<2> SurfaceGrid::centre(const unsigned int cell) const
  {
    const unsigned int i = cell % m, j = cell / m;
    return Point<2>(-0.5 * l + (i + 0.5) * h, -0.5 * l + (j + 0.5) * h);
  }

  double SurfaceGrid::sample(const Vector<double> &values, const double x,
                             const double y) const
  {
    // Position in units of cells, measured from the first cell centre.
    auto locate = [&](const double coordinate, unsigned int &lower, double &weight) {
      const double s = std::clamp((coordinate + 0.5 * l) / h - 0.5, 0., m - 1.);
      lower          = std::min<unsigned int>(static_cast<unsigned int>(std::floor(s)), m - 2);
      weight         = s - lower;
    };
    unsigned int i, j;
    double       wx, wy;
    locate(x, i, wx);
    locate(y, j, wy);
    return (1 - wx) * (1 - wy) * values[index(i, j)] +
           wx * (1 - wy) * values[index(i + 1, j)] +
           (1 - wx) * wy * values[index(i, j + 1)] +
           wx * wy * values[index(i + 1, j + 1)];
  }
} // namespace dualcontact
