// The half-space SurfaceOperator on fields in the contact frame: with three
// components it is [B] rotated into each cell's frame (checked against the
// dense matrix), symmetric, and inverted by its stiffness; with the normal
// component alone it is the normal block of the same map (a purely normal
// traction gives the same normal displacement either way), also when the
// frames are tilted (the linearized condition).

#include <dualcontact/contact/constraint.h>
#include <dualcontact/engine/halfspace/operator.h>

#include "../../check.h"

using namespace dualcontact;

namespace
{
  double dot(const SurfaceField &a, const SurfaceField &b)
  {
    return a.values() * b.values();
  }

  void check(const bool tilted)
  {
    const SurfaceGrid     grid(1.0, 6);
    const unsigned        n = grid.n_cells();
    ContactConstraint     constraint;
    for (unsigned k = 0; k < n; ++k)
      {
        const Point<2> x = grid.centre(k);
        Tensor<1, 3>   c({tilted ? 0.3 * x[0] : 0., tilted ? -0.2 * x[1] : 0., -1.});
        constraint.direction.push_back(c / c.norm());
      }
    constraint.normal_only = !tilted;
    constraint.gap.reinit(n);
    HalfSpaceOperator full(grid, SurfacePair{1., 0.3}, constraint, 3, false);
    HalfSpaceOperator normal(grid, SurfacePair{1., 0.3}, constraint, 1, true);
    CHECK(full.max_components() == 3);

    SurfaceField t(n, 3), s(n, 3), u, v;
    for (unsigned i = 0; i < 3 * n; ++i)
      t.values()[i] = std::sin(1. + 2.3 * i), s.values()[i] = std::cos(0.7 * i);
    full.compliance(t, u);
    full.compliance(s, v);
    std::cout << (tilted ? "tilted" : "flat") << " frames: <s, C t> - <t, C s> = "
              << dot(s, u) - dot(t, v) << std::endl;
    CHECK(std::abs(dot(s, u) - dot(t, v)) < 1e-12 * std::abs(dot(s, u)));
    CHECK(dot(t, u) > 0);

    // Against the dense 3N x 3N matrix in Cartesian components.
    const InfluenceOperator b(grid, SurfacePair{1., 0.3}, InfluenceComponents::all, false);
    Vector<double>          cartesian(3 * n), response;
    for (unsigned k = 0; k < n; ++k)
      {
        const auto frame = contact_frame(constraint.direction[k]);
        for (unsigned j = 0; j < 3; ++j)
          for (unsigned d = 0; d < 3; ++d)
            cartesian[d * n + k] += frame[j][d] * t(k, j);
      }
    b.vmult(response, cartesian);
    double worst = 0;
    for (unsigned k = 0; k < n; ++k)
      {
        const auto frame = contact_frame(constraint.direction[k]);
        for (unsigned j = 0; j < 3; ++j)
          {
            double expected = 0;
            for (unsigned d = 0; d < 3; ++d)
              expected += frame[j][d] * response[d * n + k];
            worst = std::max(worst, std::abs(expected - u(k, j)));
          }
      }
    CHECK(worst < 1e-14 * u.values().linfty_norm());

    // The stiffness inverts it.
    SurfaceField back(n, 3);
    full.stiffness(u, back);
    Vector<double> diff = back.values();
    diff -= t.values();
    CHECK(diff.linfty_norm() < 1e-8 * t.values().linfty_norm());

    // A normal traction: the one-component map is the normal block.
    SurfaceField p(n, 1), p3(n, 3), w, w3;
    for (unsigned k = 0; k < n; ++k)
      p(k, 0) = p3(k, 0) = -1. - 0.1 * k;
    normal.compliance(p, w);
    full.compliance(p3, w3);
    double gap = 0;
    for (unsigned k = 0; k < n; ++k)
      gap = std::max(gap, std::abs(w(k, 0) - w3(k, 0)));
    CHECK(gap < 1e-14 * w.values().linfty_norm());
  }
} // namespace

int main()
{
  check(false);
  check(true);
  return test::finish();
}
