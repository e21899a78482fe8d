// The half-space compliance on scattered surface nodes, the FEM dual's
// preconditioner (doc/theory.md section 7): self-adjoint in the
// area-weighted product; on a square grid its far terms are Love's
// rectangle coefficients (the lumped load seen from afar) and its self term
// Love's own to 1 %; and a half or quarter model with mirror images, nodes
// on the symmetry planes carrying their share of the area, gives the
// whole model's displacements.

#include <dualcontact/engine/fem/halfspace_compliance.h>
#include <dualcontact/engine/halfspace/kernels.h>

#include "../../check.h"

#include <random>

using namespace dualcontact;
using dealii::Vector;

namespace
{
  const double G = 0.7, nu = 0.3;

  std::vector<unsigned int> all(const unsigned int n)
  {
    std::vector<unsigned int> k(n);
    for (unsigned int i = 0; i < n; ++i)
      k[i] = i;
    return k;
  }

  HalfSpaceCompliance make(const std::vector<dealii::Point<3>> &x, const dealii::Vector<double> &a,
                           const Symmetry symmetry)
  {
    return HalfSpaceCompliance(x, a, all(x.size()), symmetry, G, nu,
                               [](const dealii::Vector<double> &v) { return v; });
  }

  /** The nodes of a (2K+1)^2 grid of spacing h centred on the origin, and their areas. */
  void grid_nodes(const int k, const double h, std::vector<dealii::Point<3>> &x, std::vector<double> &a,
                  const bool quarter_only)
  {
    for (int j = quarter_only ? 0 : -k; j <= k; ++j)
      for (int i = quarter_only ? 0 : -k; i <= k; ++i)
        {
          x.emplace_back(i * h, j * h, 0.);
          // A quarter model keeps half a node's area on a plane, a quarter at the origin.
          a.push_back(h * h * (quarter_only && i == 0 ? 0.5 : 1.) * (quarter_only && j == 0 ? 0.5 : 1.));
        }
  }
} // namespace

int main()
{
  // Self-adjoint in the area-weighted product, on scattered nodes with unequal areas.
  {
    std::mt19937                           rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<dealii::Point<3>>          x;
    dealii::Vector<double>                 a(30);
    for (unsigned int k = 0; k < 30; ++k)
      x.emplace_back(u(rng), u(rng), 0.1 * u(rng)), a[k] = 0.001 + 0.01 * u(rng);
    const auto     g = make(x, a, Symmetry::quarter);
    double         worst = 0, largest = 0;
    Vector<double> ei(30), ej(30), gi, gj;
    for (unsigned int i = 0; i < 30; ++i)
      for (unsigned int j = 0; j < 30; ++j)
        {
          ei = 0, ej = 0, ei[i] = 1, ej[j] = 1;
          g.apply(ej, gj), g.apply(ei, gi);
          worst   = std::max(worst, std::abs(a[i] * gj[i] - a[j] * gi[j]));
          largest = std::max(largest, std::abs(a[i] * gj[i]));
        }
    CHECK(worst <= 1e-13 * largest);
  }

  // On a square grid: Love's coefficients far off, and at the node itself.
  {
    const double                  h = 0.1;
    std::vector<dealii::Point<3>> x;
    std::vector<double>           area;
    grid_nodes(4, h, x, area, false);
    const dealii::Vector<double> a(area.begin(), area.end());
    const auto                   g      = make(x, a, Symmetry::none);
    const unsigned int           centre = x.size() / 2;
    Vector<double>               t(x.size()), u;
    t[centre] = 1;
    g.apply(t, u);
    for (unsigned int k = 0; k < x.size(); ++k)
      {
        const double love = HalfSpaceKernels::rectangle_load(2, 2, x[k][0], x[k][1], h / 2, h / 2, G, nu);
        const double r    = x[k].norm();
        if (k == centre)
          CHECK(std::abs(u[k] / love - 1) < 0.01);
        else if (r > 2.9 * h)
          CHECK(std::abs(u[k] / love - 1) < 0.01);
      }
  }

  // Images: the quarter model (nodes on the planes with their share of the
  // area) against the whole grid, under a symmetric pressure.
  {
    const double                  h = 0.05;
    std::vector<dealii::Point<3>> whole, quarter;
    std::vector<double>           a_whole, a_quarter;
    grid_nodes(6, h, whole, a_whole, false);
    grid_nodes(6, h, quarter, a_quarter, true);
    const auto pressure = [](const dealii::Point<3> &p) { return 1 + p[0] * p[0] + 3 * p[1] * p[1]; };
    Vector<double> t_whole(whole.size()), t_quarter(quarter.size()), u_whole, u_quarter;
    for (unsigned int k = 0; k < whole.size(); ++k)
      t_whole[k] = pressure(whole[k]);
    for (unsigned int k = 0; k < quarter.size(); ++k)
      t_quarter[k] = pressure(quarter[k]);
    make(whole, dealii::Vector<double>(a_whole.begin(), a_whole.end()), Symmetry::none).apply(t_whole, u_whole);
    make(quarter, dealii::Vector<double>(a_quarter.begin(), a_quarter.end()), Symmetry::quarter)
      .apply(t_quarter, u_quarter);
    double worst = 0;
    for (unsigned int k = 0; k < quarter.size(); ++k)
      for (unsigned int m = 0; m < whole.size(); ++m)
        if (whole[m].distance(quarter[k]) < 1e-12)
          worst = std::max(worst, std::abs(u_quarter[k] - u_whole[m]) / std::abs(u_whole[m]));
    CHECK(worst < 1e-12);

    // Half model: the plane x1 = 0 only.
    std::vector<dealii::Point<3>> half;
    std::vector<double>           a_half;
    Vector<double>                t_half;
    std::vector<double>           values;
    for (unsigned int m = 0; m < whole.size(); ++m)
      if (whole[m][0] >= 0)
        half.push_back(whole[m]), a_half.push_back(a_whole[m] * (whole[m][0] == 0 ? 0.5 : 1.)),
          values.push_back(t_whole[m]);
    t_half.reinit(values.size());
    for (unsigned int k = 0; k < values.size(); ++k)
      t_half[k] = values[k];
    Vector<double> u_half;
    make(half, dealii::Vector<double>(a_half.begin(), a_half.end()), Symmetry::half).apply(t_half, u_half);
    worst = 0;
    for (unsigned int k = 0; k < half.size(); ++k)
      for (unsigned int m = 0; m < whole.size(); ++m)
        if (whole[m].distance(half[k]) < 1e-12)
          worst = std::max(worst, std::abs(u_half[k] - u_whole[m]) / std::abs(u_whole[m]));
    CHECK(worst < 1e-12);
  }
  return test::finish();
}
