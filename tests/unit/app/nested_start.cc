// The nested start's transfer from a coarser mesh: the fine first set is the
// points of least gap that make up the coarse contact area. On a line of
// points under a parabola (gap x^2 - 1, equal areas) the set is the middle
// points, symmetric, a point taken while the area with half of it stays
// within the target; points of equal gap (to round-off) are taken together,
// so that no asymmetry of the ordering enters; a point that does not
// overlap (gap > 0) is never taken, whatever the area; no area, no points.
// It can fail: taken one by one instead of by groups, the target 1.1 below
// takes one of the pair at x = +-0.5 only; taken while the area before it
// is below the target (no half-point rule), the target 0.9 takes the pair at
// +-0.5 as well.

#include "../check.h"

#include <dualcontact/app/nested_start.h>

using namespace dualcontact;

namespace
{
  /** Points x = -2, -1.75, ..., 2 with gap x^2 - 1 (perturbed by round-off) and area 0.25 each. */
  void parabola(Vector<double> &gap, Vector<double> &areas)
  {
    gap.reinit(17), areas.reinit(17);
    for (unsigned int k = 0; k < 17; ++k)
      {
        const double x = -2 + 0.25 * k;
        // Round-off that breaks the tie between +x and -x, as a mesh's does.
        gap[k]   = x * x - 1 + (x > 0 ? 1e-15 : 0.);
        areas[k] = 0.25;
      }
  }

  std::vector<double> taken(const std::vector<bool> &set)
  {
    std::vector<double> x;
    for (unsigned int k = 0; k < set.size(); ++k)
      if (set[k])
        x.push_back(-2 + 0.25 * k);
    return x;
  }
} // namespace

int main()
{
  Vector<double> gap, areas;
  parabola(gap, areas);

  // 0.9: x = 0 (0.25), the pair at +-0.25 (0.75 in all); the pair at +-0.5
  // would need 0.75 + 0.25 = 1.0 within 0.9.
  CHECK(taken(first_set_of_area(gap, areas, 0.9)) == (std::vector<double>{-0.25, 0., 0.25}));
  // 1.1: the pair at +-0.5 too (0.75 + 0.25 <= 1.1), both of them.
  CHECK(taken(first_set_of_area(gap, areas, 1.1)) == (std::vector<double>{-0.5, -0.25, 0., 0.25, 0.5}));
  // Every overlapping point and the two touching ones: x = -1 has gap 0, x = 1
  // a round-off above it, taken with it as the same gap; none beyond.
  const auto all = taken(first_set_of_area(gap, areas, 100.));
  CHECK(all.size() == 9 && all.front() == -1. && all.back() == 1.);
  // Less than half the deepest point: nothing.
  CHECK(taken(first_set_of_area(gap, areas, 0.1)).empty());
  CHECK(taken(first_set_of_area(gap, areas, 0.)).empty());
  // Nothing overlaps: nothing, whatever the area.
  for (auto &g : gap)
    g += 2;
  CHECK(taken(first_set_of_area(gap, areas, 100.)).empty());
  CHECK(first_set_of_area(Vector<double>(), Vector<double>(), 1.).empty());
  return test::finish();
}
