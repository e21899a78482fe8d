// The sphere's height and level set stay exact for radii far from 1: the
// textbook R - sqrt(R^2 - r^2) loses every digit to cancellation once R^2
// swamps r^2 (a ball of radius 1e10 came out flat), and R^2 overflows
// beyond 1e154. Checked against the series r^2/(2R) + r^4/(8R^3) and
// against the exact form at R = 1.

#include <dualcontact/stamp/stamp.h>

#include "../check.h"

#include <cmath>

using namespace dualcontact;

int main()
{
  for (const double R : {1.0, 1e5, 1e10, 1e20, 1e30})
    {
      const auto stamp = make_stamp({"sphere", R});
      for (const double r : {1e-3, 0.1, 0.5})
        {
          const double series = r * r / (2 * R) + std::pow(r, 4) / (8 * R * R * R);
          const double h      = stamp->height(Point<2>(r, 0));
          if (R > 1)
            CHECK(std::abs(h - series) <= 1e-12 * series);
          else
            CHECK_CLOSE(h, R - std::sqrt(R * R - r * r), 1e-15);
          CHECK(h > 0);
          // The level set at depth 0 (the ball's surface at x3 = -f): a
          // point d beyond it along x3, towards the body, lies d cos(theta)
          // outside the ball.
          const double d     = 1e-3 * h;
          const double cos_t = std::sqrt(1 - (r / R) * (r / R));
          const double ls    = stamp->level_set(Point<3>(r, 0, -h + d), 0.);
          CHECK(std::abs(ls - d * cos_t) <= 1e-3 * d);
        }
    }
  // Right at the rim and beyond it the profile is out of reach, not NaN.
  const auto ball = make_stamp({"sphere", 1e20});
  CHECK(std::isfinite(ball->height(Point<2>(1e20, 0))));
  CHECK(std::isfinite(ball->height(Point<2>(2e20, 0))));
  return test::finish();
}
