// The element stiffness of dualcontact's elasticity (elastic_cell_matrix)
// against a manufactured solution: u = (sin(pi x) sin(pi y), cos(pi x) sin(2 y)
// [, ...]) on the unit square/cube, body force from -div sigma(u), Dirichlet
// data u on the whole boundary. The L2 error must fall at rate p + 1 and the
// H1 error at rate p for FE_Q of degree p; also for Q1 with the volumetric
// term on the cell-mean divergence (B-bar), which must keep those rates.

#include <dualcontact/engine/fem/elasticity.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include "../../check.h"

using namespace dealii;
using namespace dualcontact;

namespace
{
  const double G = 1.0, nu = 0.3;

  template <int dim>
  class Exact : public Function<dim>
  {
  public:
    Exact() : Function<dim>(dim) {}
    double value(const Point<dim> &p, const unsigned c) const override
    {
      const double x = p[0], y = p[1], z = dim == 3 ? p[2] : 0.;
      switch (c)
        {
          case 0: return std::sin(M_PI * x) * std::sin(M_PI * y) + z * z;
          case 1: return std::cos(M_PI * x) * std::sin(2 * y) + x * z;
          default: return std::sin(x + 2 * y) * std::cos(z);
        }
    }
    Tensor<1, dim> gradient(const Point<dim> &p, const unsigned c) const override
    {
      // Central differences of value(): exact enough for errors above 1e-9.
      Tensor<1, dim> g;
      const double   h = 1e-5;
      for (unsigned d = 0; d < dim; ++d)
        {
          Point<dim> a = p, b = p;
          a[d] += h, b[d] -= h;
          g[d] = (value(a, c) - value(b, c)) / (2 * h);
        }
      return g;
    }
  };

  /** f = -div sigma(u), by central differences of the stress of Exact. */
  template <int dim>
  Tensor<1, dim> body_force(const Exact<dim> &u, const Point<dim> &p)
  {
    auto sigma = [&](const Point<dim> &x) {
      Tensor<2, dim> grad;
      for (unsigned c = 0; c < dim; ++c)
        grad[c] = u.gradient(x, c);
      return stress<dim>(grad, G, nu);
    };
    Tensor<1, dim> f;
    const double   h = 1e-3;
    for (unsigned d = 0; d < dim; ++d)
      {
        Point<dim> a = p, b = p;
        a[d] += h, b[d] -= h;
        const SymmetricTensor<2, dim> ds = (sigma(a) - sigma(b)) / (2 * h);
        for (unsigned i = 0; i < dim; ++i)
          f[i] -= ds[i][d];
      }
    return f;
  }

  template <int dim>
  std::pair<double, double> solve(const unsigned degree, const unsigned refinements,
                                  const bool mean_dilatation)
  {
    Triangulation<dim> tria;
    GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(refinements);
    FESystem<dim>   fe(FE_Q<dim>(degree), dim);
    DoFHandler<dim> dofs(tria);
    dofs.distribute_dofs(fe);
    const Exact<dim>          exact;
    AffineConstraints<double> constraints;
    VectorTools::interpolate_boundary_values(dofs, 0, exact, constraints);
    constraints.close();
    DynamicSparsityPattern dsp(dofs.n_dofs());
    DoFTools::make_sparsity_pattern(dofs, dsp, constraints, false);
    SparsityPattern sp;
    sp.copy_from(dsp);
    SparseMatrix<double> matrix(sp);
    Vector<double>       rhs(dofs.n_dofs()), solution(dofs.n_dofs());

    const QGauss<dim>  quadrature(degree + 2);
    FEValues<dim>      fv(fe, quadrature,
                     update_gradients | update_values | update_quadrature_points | update_JxW_values);
    FullMatrix<double> k;
    Vector<double>     local_rhs(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> local_dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        fv.reinit(cell);
        elastic_cell_matrix(fv, G, nu, mean_dilatation, k);
        local_rhs = 0;
        for (unsigned q = 0; q < quadrature.size(); ++q)
          {
            const Tensor<1, dim> f = body_force(exact, fv.quadrature_point(q));
            for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
              local_rhs[i] += fv[FEValuesExtractors::Vector(0)].value(i, q) * f * fv.JxW(q);
          }
        cell->get_dof_indices(local_dofs);
        constraints.distribute_local_to_global(k, local_rhs, local_dofs, matrix, rhs);
      }
    SparseDirectUMFPACK direct;
    direct.initialize(matrix);
    direct.vmult(solution, rhs);
    constraints.distribute(solution);

    Vector<float> cell_error(tria.n_active_cells());
    VectorTools::integrate_difference(dofs, solution, exact, cell_error, QGauss<dim>(degree + 3),
                                      VectorTools::L2_norm);
    const double l2 = VectorTools::compute_global_error(tria, cell_error, VectorTools::L2_norm);
    VectorTools::integrate_difference(dofs, solution, exact, cell_error, QGauss<dim>(degree + 3),
                                      VectorTools::H1_seminorm);
    const double h1 = VectorTools::compute_global_error(tria, cell_error, VectorTools::H1_seminorm);
    return {l2, h1};
  }

  template <int dim>
  void check_rates(const unsigned degree, const unsigned first, const unsigned last,
                   const bool mean_dilatation = false)
  {
    std::vector<std::pair<double, double>> e;
    for (unsigned r = first; r <= last; ++r)
      e.push_back(solve<dim>(degree, r, mean_dilatation));
    const double l2_rate = std::log2(e[e.size() - 2].first / e.back().first);
    const double h1_rate = std::log2(e[e.size() - 2].second / e.back().second);
    std::cout << dim << "d Q" << degree << (mean_dilatation ? " mean dilatation" : "") << ": L2 errors";
    for (auto &x : e)
      std::cout << " " << x.first;
    std::cout << ", rates L2 " << l2_rate << " H1 " << h1_rate << std::endl;
    CHECK_CLOSE(l2_rate, degree + 1., 0.15);
    CHECK_CLOSE(h1_rate, double(degree), 0.15);
  }
} // namespace

int main()
{
  check_rates<2>(1, 3, 6);
  check_rates<2>(2, 2, 5);
  check_rates<3>(1, 1, 4);
  check_rates<2>(1, 3, 6, true);
  check_rates<3>(1, 1, 4, true);
  return test::finish();
}
