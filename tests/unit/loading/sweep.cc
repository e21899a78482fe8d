// Loading/Sweep: each point is the scene with the one entry replaced; the
// free-rolling point switches rolling to free for that point only and
// starts from the creepage before; the summary column is the quantity's
// key.

#include "../check.h"

#include <dualcontact/loading/parameters.h>

using namespace dualcontact;

int main()
{
  LoadingParameters loading{};
  loading.mode                          = LoadingMode::depth;
  loading.depth                         = 0.1;
  loading.rolling.mode                  = RollingMode::creepage;
  loading.rolling.longitudinal_creepage = 0.;

  loading.sweep.quantity = SweepQuantity::depth;
  loading.sweep.values   = {{0.02, false}, {0.05, false}};
  apply_sweep_point(loading, 1);
  CHECK(loading.depth == 0.05);
  CHECK(loading.sweep.column() == "depth");
  CHECK(loading.sweep.swept_entry() == "Loading/Depth");

  loading.sweep.quantity = SweepQuantity::longitudinal_creepage;
  loading.sweep.values   = {{0.003, false}, {0., true}, {0.006, false}};
  apply_sweep_point(loading, 0);
  CHECK(loading.rolling.mode == RollingMode::creepage && loading.rolling.longitudinal_creepage == 0.003);
  apply_sweep_point(loading, 1);
  CHECK(loading.rolling.mode == RollingMode::free);
  CHECK(loading.rolling.longitudinal_creepage == 0.003); // the search starts there
  apply_sweep_point(loading, 2);
  CHECK(loading.rolling.mode == RollingMode::creepage && loading.rolling.longitudinal_creepage == 0.006);
  CHECK(loading.sweep.column() == "longitudinal_creepage");

  loading.sweep.quantity = SweepQuantity::spin_creepage;
  loading.sweep.values   = {{1.5, false}};
  apply_sweep_point(loading, 0);
  CHECK(loading.rolling.spin_creepage == 1.5);
  CHECK(loading.depth == 0.05); // the other entries stay
  return test::finish();
}
