// The paper's Fig. 3 gap taken apart (benchmarks/fig3_breakdown/README.md).
//
//   fig3_breakdown [M ...]        (default: 16 32 64)
//
// The paper finds the centre pressures under the two non-penetration
// conditions (4.1) 15 % apart on its ball (R = 1, delta = 0.1627, mu = 1,
// nu = 0.3, side 1); dualcontact finds +9.6 %. The first condition's
// discretisation involves choices the paper does not state. Each is a
// switch here, and every combination is solved on the same grid with the
// library's influence matrix, primal iteration and scheme:
//  - where the traction acts: along the stamp's normal c (dualcontact: the
//    condition c . u <= g and its multiplier) or along the body's normal
//    e3 (a pure pressure, read against c . u);
//  - the (1 - 2 nu) coupling of normal and tangential components in [B]:
//    kept, or dropped;
//  - the gap of a cell: at its centre, or averaged over it (4 x 4 Gauss
//    points);
//  - the condition itself: linearized, Psi + u . grad Psi >= 0, or exact,
//    Psi(x + u) >= 0, by relinearizing about the last displacement until
//    the pressure stops changing.
// The run also checks itself: the combination dualcontact uses must give
// the answer of the library's own constraint and operator (exit 1 if not).

#include <dualcontact/contact/constraint.h>
#include <dualcontact/contact/formulation.h>
#include <dualcontact/contact/law/contact_law.h>
#include <dualcontact/engine/halfspace/influence_operator.h>
#include <dualcontact/engine/halfspace/operator.h>
#include <dualcontact/iteration/driver.h>
#include <dualcontact/iteration/spectrum.h>
#include <dualcontact/stamp/stamp.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dualcontact;

namespace
{
  constexpr double depth = 0.1627, shear_modulus = 1, poisson_ratio = 0.3;

  /** The half-space's outward normal -e3: a pressure's direction. */
  Tensor<1, 3> body_normal()
  {
    Tensor<1, 3> n;
    n[2] = -1;
    return n;
  }

  struct Choice
  {
    bool traction_along_stamp_normal = true;
    bool coupling                    = true;
    bool cell_average_gap            = false;
    bool exact                       = false;
  };

  /**
   * [B] with the traction along one direction per cell and the displacement
   * read along another, the coupling blocks kept or dropped.
   */
  class VariantOperator : public SurfaceOperator
  {
  public:
    VariantOperator(const SurfaceGrid &grid, const bool coupling)
      : grid(grid)
      , matrix(grid, SurfacePair{shear_modulus, poisson_ratio}, InfluenceComponents::all, true)
      , coupling(coupling)
      , areas(grid.n_cells())
    {
      areas = grid.cell_area();
    }

    std::vector<Tensor<1, 3>> traction_direction, reading_direction;

    unsigned int n_points() const override { return grid.n_cells(); }
    unsigned int max_components() const override { return 1; }
    const Vector<double> &point_areas() const override { return areas; }
    void stiffness(const SurfaceField &, SurfaceField &) override
    {
      throw std::logic_error("the breakdown iterates on the pressure only");
    }

    /** The three displacement components at every cell under the normal traction t. */
    std::vector<Tensor<1, 3>> displacement(const SurfaceField &t) const
    {
      const unsigned int n = grid.n_cells();
      Vector<double>     load(3 * n), response(3 * n), part(3 * n);
      for (unsigned int c = 0; c < 3; ++c)
        for (unsigned int k = 0; k < n; ++k)
          load[c * n + k] = traction_direction[k][matrix.axis(c)] * t(k, 0);
      if (coupling)
        matrix.vmult(response, load);
      else // each group of components answers its own load only
        for (const bool normal : {true, false})
          {
            Vector<double> group(load);
            for (unsigned int c = 0; c < 3; ++c)
              if ((matrix.axis(c) == 2) != normal)
                for (unsigned int k = 0; k < n; ++k)
                  group[c * n + k] = 0;
            matrix.vmult(part, group);
            for (unsigned int c = 0; c < 3; ++c)
              if ((matrix.axis(c) == 2) == normal)
                for (unsigned int k = 0; k < n; ++k)
                  response[c * n + k] = part[c * n + k];
          }
      std::vector<Tensor<1, 3>> u(n);
      for (unsigned int c = 0; c < 3; ++c)
        for (unsigned int k = 0; k < n; ++k)
          u[k][matrix.axis(c)] = response[c * n + k];
      return u;
    }

    void compliance(const SurfaceField &t, SurfaceField &u) override
    {
      const auto d = displacement(t);
      u.reinit(t.n_points(), 1);
      for (unsigned int k = 0; k < d.size(); ++k)
        u(k, 0) = reading_direction[k] * d[k];
      ++n_applications;
    }

  private:
    const SurfaceGrid &grid;
    InfluenceOperator  matrix;
    const bool         coupling;
    Vector<double>     areas;
  };

  const ContactLaw &frictionless()
  {
    static dealii::ParameterHandler prm;
    static const auto               law = contact_law_registry().create("frictionless", prm);
    return *law;
  }

  /** Anderson at 0.9 of its stable step, from p^0 = 1 or @p start, until the pressure moves < 1e-10. */
  Vector<double> solve(SurfaceOperator &body, const Vector<double> &gap, const Vector<double> &start)
  {
    auto            form   = make_formulation(Algorithm::primal, body, frictionless(), gap);
    auto            scheme = scheme_registry().create("anderson");
    MonitorSettings settings;
    settings.tolerance      = 1e-10;
    settings.max_iterations = 50000;
    ConvergenceMonitor monitor(settings, false);
    SurfaceField       x;
    form->initial_iterate(1., x);
    if (start.size() == x.n_points())
      for (unsigned int k = 0; k < start.size(); ++k)
        x(k, 0) = start[k];
    const double rho = 0.9 * scheme->traits.stable_step_factor * stable_step_limit(*form);
    const auto   r   = run_iteration(*form, *scheme, monitor, rho, x,
                                     [](const IterationRecord &, const SurfaceState &) {});
    if (!r.converged)
      throw std::runtime_error("a breakdown solve did not converge: " + r.stop_reason);
    return form->state().normal_traction();
  }

  /** The linearized condition's direction and gap at x, as make_contact_constraint has them. */
  std::pair<Tensor<1, 3>, double> linearized_at(const Stamp &stamp, const Point<3> &x)
  {
    const Tensor<1, 3> grad = stamp.level_set_gradient(x, depth);
    return {-grad / grad.norm(), stamp.level_set(x, depth) / grad.norm()};
  }

  /** The centre pressure (positive) and the total force under one choice. */
  std::pair<double, double> solve_linearized(const SurfaceGrid &grid, const Stamp &stamp, const Choice &choice)
  {
    const unsigned int n = grid.n_cells();
    VariantOperator    body(grid, choice.coupling);
    std::vector<Point<3>> centres(n);
    for (unsigned int k = 0; k < n; ++k)
      centres[k] = Point<3>(grid.centre(k)[0], grid.centre(k)[1], 0.);
    const dealii::QGauss<2>   average(4);
    const double              h = std::sqrt(grid.cell_area());
    std::vector<Tensor<1, 3>> u(n); // the displacement the exact condition relinearizes about
    Vector<double>            gap(n), pressure;
    body.traction_direction.resize(n);
    body.reading_direction.resize(n);
    for (unsigned int round = 0; round < (choice.exact ? 50 : 1); ++round)
      {
        for (unsigned int k = 0; k < n; ++k)
          {
            const auto [c, g]          = linearized_at(stamp, centres[k] + u[k]);
            body.reading_direction[k]  = c;
            body.traction_direction[k] = choice.traction_along_stamp_normal ? c : body_normal();
            gap[k]                     = g + c * u[k]; // Psi(x + u^k) + grad Psi . (u - u^k) >= 0
            if (choice.cell_average_gap)
              {
                gap[k] = 0;
                for (unsigned int q = 0; q < average.size(); ++q)
                  {
                    const Point<3> y = centres[k] + u[k] +
                                       Point<3>(h * (average.point(q)[0] - 0.5), h * (average.point(q)[1] - 0.5), 0.);
                    gap[k] += average.weight(q) * (linearized_at(stamp, y).second + c * u[k]);
                  }
              }
          }
        const Vector<double> previous = pressure;
        pressure = solve(body, gap, previous); // the last round's pressure as the start

        if (!choice.exact)
          break;
        SurfaceField t(n, 1);
        for (unsigned int k = 0; k < n; ++k)
          t(k, 0) = -pressure[k];
        u = body.displacement(t);
        if (previous.size() == n)
          {
            Vector<double> change(pressure);
            change -= previous;
            if (change.linfty_norm() < 1e-9)
              break;
          }
      }
    // Internally p <= 0 (doc/conventions.md); reported as magnitudes.
    double force = 0;
    for (unsigned int k = 0; k < n; ++k)
      force += pressure[k] * body.traction_direction[k][2] * grid.cell_area();
    return {-grid.sample(pressure, 0., 0.), force};
  }

  /** The normal-gap condition, at the cell centre or averaged over the cell. */
  std::pair<double, double> solve_normal_gap(const SurfaceGrid &grid, const Stamp &stamp, const bool average_gap)
  {
    const unsigned int n = grid.n_cells();
    VariantOperator    body(grid, true);
    body.traction_direction.assign(n, body_normal());
    body.reading_direction = body.traction_direction;
    const dealii::QGauss<2> average(average_gap ? 4 : 1);
    const double            h = std::sqrt(grid.cell_area());
    Vector<double>          gap(n);
    for (unsigned int k = 0; k < n; ++k)
      for (unsigned int q = 0; q < average.size(); ++q)
        gap[k] += average.weight(q) *
                  stamp.distance_along(Point<3>(grid.centre(k)[0] + h * (average.point(q)[0] - 0.5),
                                                grid.centre(k)[1] + h * (average.point(q)[1] - 0.5), 0.),
                                       body_normal(), depth);
    const Vector<double> pressure = solve(body, gap, Vector<double>());
    return {-grid.sample(pressure, 0., 0.), pressure.l1_norm() * grid.cell_area()};
  }

  /** The library's own linearized problem: the constraint and operator dualcontact runs. */
  std::pair<double, double> solve_as_dualcontact(const SurfaceGrid &grid, const Stamp &stamp)
  {
    std::vector<Point<2>> points;
    for (unsigned int k = 0; k < grid.n_cells(); ++k)
      points.push_back(grid.centre(k));
    const auto        constraint = make_contact_constraint(points, stamp, depth, Condition::linearized);
    HalfSpaceOperator body(grid, SurfacePair{shear_modulus, poisson_ratio}, constraint, 1, true);
    const Vector<double> pressure = solve(body, constraint.gap, Vector<double>());
    double               force    = 0;
    for (unsigned int k = 0; k < grid.n_cells(); ++k)
      force += pressure[k] * constraint.direction[k][2] * grid.cell_area();
    return {-grid.sample(pressure, 0., 0.), force};
  }
} // namespace

int main(int argc, char **argv)
{
  std::vector<unsigned int> sizes;
  for (int i = 1; i < argc; ++i)
    sizes.push_back(std::stoi(argv[i]));
  if (sizes.empty())
    sizes = {16, 32, 64};
  const auto stamp = make_stamp(StampParameters{"sphere", 1.});
  bool       consistent = true;
  std::cout << std::setprecision(4) << std::fixed;
  for (const unsigned int m : sizes)
    {
      const SurfaceGrid grid(1.0, m);
      const auto [p_normal, f_normal]   = solve_normal_gap(grid, *stamp, false);
      const auto [p_average, f_average] = solve_normal_gap(grid, *stamp, true);
      std::cout << "M = " << m << ": normal gap, centre pressure " << p_normal << ", force " << f_normal
                << "; with the cell-average gap " << p_average << " (" << std::showpos
                << 100 * (p_average / p_normal - 1) << std::noshowpos << " %)\n"
                << "| M | traction along | coupling | gap of a cell | condition | centre pressure | "
                   "/ normal gap - 1 | force | / normal gap - 1 |\n|---|---|---|---|---|---|---|---|---|\n";
      for (const bool exact : {false, true})
        for (const bool average : {false, true})
          for (const bool coupling : {true, false})
            for (const bool along_c : {true, false})
              {
                const auto [p, f] = solve_linearized(grid, *stamp, Choice{along_c, coupling, average, exact});
                std::cout << "| " << m << " | " << (along_c ? "stamp normal" : "body normal") << " | "
                          << (coupling ? "kept" : "dropped") << " | " << (average ? "average" : "centre")
                          << " | " << (exact ? "exact" : "linearized") << " | " << p << " | "
                          << std::showpos << 100 * (p / p_normal - 1) << " % | " << std::noshowpos << f
                          << " | " << std::showpos << 100 * (f / f_normal - 1) << " % |" << std::noshowpos
                          << std::endl;
                if (along_c && coupling && !average && !exact)
                  {
                    const auto [p_lib, f_lib] = solve_as_dualcontact(grid, *stamp);
                    if (std::abs(p_lib - p) > 1e-7 * p || std::abs(f_lib - f) > 1e-7 * f)
                      {
                        std::cout << "FAIL: the library's own linearized problem gives " << p_lib << ", "
                                  << f_lib << std::endl;
                        consistent = false;
                      }
                  }
              }
    }
  return consistent ? 0 : 1;
}
