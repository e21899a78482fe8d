// Two elastic bodies on the half-space grid: the stamp as the body's mirror
// image. A rigid stamp leaves the body's own [B]; the normal-normal and
// tangential-tangential influences of two bodies add and the coupling ones
// subtract, so identical bodies do not couple and swapping the bodies turns
// the coupling's sign; with the coupling off it is zero; the normal block
// of two bodies is that of one body with (1 - nu)/G summed (Hertz's E*);
// and the pair's [B] is symmetric and positive definite.

#include <dualcontact/engine/halfspace/influence_operator.h>
#include <dualcontact/engine/halfspace/kernels.h>
#include <dualcontact/engine/halfspace/surface_pair.h>

#include "../../check.h"
#include "matrix_facts.h"

using namespace dualcontact;

int main()
{
  const double G1 = 0.8, nu1 = 0.3, G2 = 2.5, nu2 = 0.2, h = 0.5 * 0.1;
  const SurfacePair rigid{G1, nu1};
  const SurfacePair pair{G1, nu1, G2, nu2};
  const SurfacePair swapped{G2, nu2, G1, nu1};
  const SurfacePair identical{G1, nu1, G1, nu1};
  const SurfacePair uncoupled{G1, nu1, G2, nu2, false};
  double            worst_rigid = 0, worst_sum = 0, worst_swap = 0, largest_coupling = 0, identical_coupling = 0;
  for (const double x : {0., 0.07, 0.3})
    for (const double y : {0., -0.11, 0.25})
      for (unsigned a = 0; a < 3; ++a)
        for (unsigned b = 0; b < 3; ++b)
          {
            const double one = HalfSpaceKernels::rectangle_load(a, b, x, y, h, h, G1, nu1);
            const double two = HalfSpaceKernels::rectangle_load(a, b, x, y, h, h, G2, nu2);
            const bool   couples = (a == 2) != (b == 2);
            worst_rigid = std::max(worst_rigid, std::abs(rigid.rectangle_load(a, b, x, y, h, h) - one));
            worst_sum   = std::max(worst_sum, std::abs(pair.rectangle_load(a, b, x, y, h, h) -
                                                       (couples ? one - two : one + two)));
            worst_swap  = std::max(worst_swap, std::abs(swapped.rectangle_load(a, b, x, y, h, h) +
                                                        (couples ? 1. : -1.) * pair.rectangle_load(a, b, x, y, h, h)));
            if (couples)
              {
                largest_coupling   = std::max(largest_coupling, std::abs(one));
                identical_coupling = std::max(identical_coupling, std::abs(identical.rectangle_load(a, b, x, y, h, h)));
                CHECK(uncoupled.rectangle_load(a, b, x, y, h, h) == 0);
              }
          }
  CHECK(worst_rigid == 0);
  CHECK(worst_sum < 1e-15);
  CHECK(worst_swap < 1e-15);
  CHECK(largest_coupling > 0 && identical_coupling < 1e-15 * largest_coupling);

  // The normal block: one body with (1 - nu)/G = (1 - nu1)/G1 + (1 - nu2)/G2 (at nu = 0).
  const double G_star = 1. / ((1 - nu1) / G1 + (1 - nu2) / G2);
  for (const double x : {0., 0.13})
    CHECK_CLOSE(pair.rectangle_load(2, 2, x, 0.02, h, h), HalfSpaceKernels::rectangle_load(2, 2, x, 0.02, h, h, G_star, 0.),
                1e-14 * HalfSpaceKernels::rectangle_load(2, 2, 0, 0, h, h, G_star, 0.));

  // Symmetric and positive definite with three components.
  const SurfaceGrid          grid(1.0, 5);
  const InfluenceOperator    b(grid, pair, InfluenceComponents::all, false);
  const dealii::FullMatrix<double> matrix = b.assemble_dense();
  CHECK(test::relative_asymmetry(matrix) <= 1e-14);
  CHECK(test::smallest_eigenvalue(matrix) > 0);
  return test::finish();
}
