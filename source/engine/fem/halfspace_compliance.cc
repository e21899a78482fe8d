#include <dualcontact/engine/fem/halfspace_compliance.h>

#include <cmath>

namespace dualcontact
{
  HalfSpaceCompliance::HalfSpaceCompliance(
    const std::vector<dealii::Point<3>> &points, const dealii::Vector<double> &areas,
    const std::vector<unsigned int> &owned, const Symmetry symmetry, const double shear_modulus,
    const double poisson_ratio, std::function<dealii::Vector<double>(const dealii::Vector<double> &)> gather)
    : points(points)
    , areas(areas)
    , owned(owned)
    , scale((1 - poisson_ratio) / (2 * M_PI * shear_modulus))
    , gather(std::move(gather))
  {
    mirrors.emplace_back(1, 1, 1);
    if (symmetry != Symmetry::none)
      mirrors.emplace_back(-1, 1, 1);
    if (symmetry == Symmetry::quarter)
      {
        mirrors.emplace_back(1, -1, 1);
        mirrors.emplace_back(-1, -1, 1);
      }
  }

  void HalfSpaceCompliance::apply(const dealii::Vector<double> &t, dealii::Vector<double> &u) const
  {
    const unsigned int     n = points.size();
    dealii::Vector<double> mine(n);
    // Closer than this is the node itself (an image on its symmetry plane).
    double smallest_area = areas.linfty_norm();
    for (unsigned int j = 0; j < n; ++j)
      smallest_area = std::min(smallest_area, areas[j]);
    const double same = 1e-6 * std::sqrt(smallest_area);
    for (const unsigned int i : owned)
      {
        double sum = 0;
        for (unsigned int j = 0; j < n; ++j)
          {
            if (t[j] == 0)
              continue;
            double own_area = 0, near = 0;
            for (const auto &m : mirrors)
              {
                const double dx = points[i][0] - m[0] * points[j][0], dy = points[i][1] - m[1] * points[j][1],
                             dz = points[i][2] - points[j][2];
                const double r  = std::sqrt(dx * dx + dy * dy + dz * dz);
                if (r < same)
                  own_area += areas[j];
                else
                  near += areas[j] / r;
              }
            // The disc's centre: (1 - nu)/mu sqrt(A/pi) = 2 pi scale sqrt(A/pi).
            sum += t[j] * scale * (near + self_factor * 2 * M_PI * std::sqrt(own_area / M_PI));
          }
        mine[i] = sum;
      }
    u = gather(mine);
  }
} // namespace dualcontact
