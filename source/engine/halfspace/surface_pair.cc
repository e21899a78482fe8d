#include <dualcontact/engine/halfspace/kernels.h>
#include <dualcontact/engine/halfspace/surface_pair.h>

namespace dualcontact
{
  double SurfacePair::rectangle_load(const unsigned int alpha, const unsigned int beta, const double x,
                                     const double y, const double a, const double b) const
  {
    const bool couples = (alpha == 2) != (beta == 2);
    if (couples && !coupled)
      return 0.;
    double u = HalfSpaceKernels::rectangle_load(alpha, beta, x, y, a, b, body_shear_modulus, body_poisson_ratio);
    if (stamp_shear_modulus > 0)
      u += (couples ? -1. : 1.) * HalfSpaceKernels::rectangle_load(alpha, beta, x, y, a, b, stamp_shear_modulus,
                                                                  stamp_poisson_ratio);
    return u;
  }
} // namespace dualcontact
