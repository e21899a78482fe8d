// The mean-dilatation (B-bar) element stiffness, on its own and in a patch:
// - symmetric, and rigid motions cost nothing, on a distorted cell;
// - the patch test: on a patch of distorted cells, a linear displacement
//   prescribed on the boundary is reproduced exactly inside, at nu = 0.3 and
//   at nu = 0.4999 (a constant strain has a constant divergence, which the
//   cell mean keeps);
// - the locking it removes: a cantilever-like block loaded by a shear
//   traction at nu = 0.4999 moves under Q1 with the full volumetric term
//   far less than with the mean one (full Q1 locks), and the mean one
//   agrees with Q2 to a few per cent.

#include <dualcontact/engine/fem/elasticity.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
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
  const double G = 1.0;

  /** A distorted quadrilateral: the unit square with its corners moved. */
  void check_one_cell(const bool mean)
  {
    Triangulation<2> tria;
    GridGenerator::general_cell(tria, {Point<2>(0, 0), Point<2>(1.2, 0.1), Point<2>(-0.1, 0.9),
                                       Point<2>(1.0, 1.3)});
    FESystem<2>   fe(FE_Q<2>(1), 2);
    DoFHandler<2> dofs(tria);
    dofs.distribute_dofs(fe);
    FEValues<2> fv(fe, QGauss<2>(2), update_gradients | update_JxW_values | update_quadrature_points);
    fv.reinit(dofs.begin_active());
    FullMatrix<double> k;
    elastic_cell_matrix(fv, G, 0.4999, mean, k);
    double asymmetry = 0, scale = 0;
    for (unsigned i = 0; i < k.m(); ++i)
      for (unsigned j = 0; j < k.n(); ++j)
        asymmetry = std::max(asymmetry, std::abs(k(i, j) - k(j, i))), scale = std::max(scale, std::abs(k(i, j)));
    CHECK(asymmetry <= 1e-12 * scale);
    // Rigid motions: two translations and the rotation (-y, x).
    const auto cell = dofs.begin_active();
    for (unsigned mode = 0; mode < 3; ++mode)
      {
        Vector<double> r(fe.n_dofs_per_cell()), f(fe.n_dofs_per_cell());
        for (unsigned i = 0; i < r.size(); ++i)
          {
            const unsigned c = fe.system_to_component_index(i).first;
            const Point<2> x = cell->vertex(fe.system_to_component_index(i).second);
            r[i] = mode < 2 ? double(c == mode) : (c == 0 ? -x[1] : x[0]);
          }
        k.vmult(f, r);
        CHECK(f.linfty_norm() <= 1e-10 * scale);
      }
  }

  /**
   * The displacement on @p dofs with u = g on boundary id 0 and the
   * traction (0, @p shear) on boundary id 1, by a direct solve.
   */
  Vector<double> solve(const DoFHandler<2> &dofs, const double nu, const bool mean, const Function<2> &g,
                       const double shear)
  {
    const FiniteElement<2>   &fe = dofs.get_fe();
    AffineConstraints<double> constraints;
    VectorTools::interpolate_boundary_values(dofs, 0, g, constraints);
    constraints.close();
    DynamicSparsityPattern dsp(dofs.n_dofs());
    DoFTools::make_sparsity_pattern(dofs, dsp, constraints, false);
    SparsityPattern sp;
    sp.copy_from(dsp);
    SparseMatrix<double> matrix(sp);
    Vector<double>       rhs(dofs.n_dofs()), u(dofs.n_dofs());
    const unsigned       n = fe.degree + 1;
    FEValues<2>          fv(fe, QGauss<2>(n), update_gradients | update_JxW_values);
    FEFaceValues<2>      ff(fe, QGauss<1>(n), update_values | update_JxW_values);
    FullMatrix<double>                   k;
    Vector<double>                       local(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> local_dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        fv.reinit(cell);
        elastic_cell_matrix(fv, G, nu, mean, k);
        local = 0;
        for (const unsigned f : cell->face_indices())
          if (shear != 0 && cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 1)
            {
              ff.reinit(cell, f);
              for (unsigned q = 0; q < ff.n_quadrature_points; ++q)
                for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                  local[i] += ff.shape_value_component(i, q, 1) * shear * ff.JxW(q);
            }
        cell->get_dof_indices(local_dofs);
        constraints.distribute_local_to_global(k, local, local_dofs, matrix, rhs);
      }
    SparseDirectUMFPACK direct;
    direct.initialize(matrix);
    direct.vmult(u, rhs);
    constraints.distribute(u);
    return u;
  }

  /** Solve on @p tria with u = g on the boundary and no load; the largest nodal error against g. */
  double patch_error(const Triangulation<2> &tria, const double nu, const bool mean, const Function<2> &g)
  {
    FESystem<2>   fe(FE_Q<2>(1), 2);
    DoFHandler<2> dofs(tria);
    dofs.distribute_dofs(fe);
    Vector<double> error = solve(dofs, nu, mean, g, 0.), exact(dofs.n_dofs());
    VectorTools::interpolate(dofs, g, exact);
    error -= exact;
    return error.linfty_norm();
  }

  /** u = A x + b, a constant strain with a rotation. */
  class Linear : public Function<2>
  {
  public:
    Linear() : Function<2>(2) {}
    double value(const Point<2> &p, const unsigned c) const override
    {
      return c == 0 ? 0.01 + 0.02 * p[0] - 0.03 * p[1] : -0.02 + 0.05 * p[0] + 0.04 * p[1];
    }
  };

  /** Tip deflection of a 4 x 1 beam-like plate, fixed at x = 0, sheared at x = 4. */
  double tip_deflection(const unsigned degree, const double nu, const bool mean)
  {
    Triangulation<2> tria;
    GridGenerator::subdivided_hyper_rectangle(tria, {16, 4}, Point<2>(0, 0), Point<2>(4, 1), true);
    FESystem<2>   fe(FE_Q<2>(degree), 2);
    DoFHandler<2> dofs(tria);
    dofs.distribute_dofs(fe);
    const Vector<double> u = solve(dofs, nu, mean, Functions::ZeroFunction<2>(2), 1e-3);
    Vector<double>       at(2);
    VectorTools::point_value(dofs, u, Point<2>(4, 0.5), at);
    return at[1];
  }
} // namespace

int main()
{
  check_one_cell(false);
  check_one_cell(true);

  Triangulation<2> patch;
  GridGenerator::subdivided_hyper_cube(patch, 4);
  GridTools::distort_random(0.25, patch, /*keep_boundary=*/true, /*seed=*/7);
  for (const double nu : {0.3, 0.4999})
    for (const bool mean : {false, true})
      {
        const double e = patch_error(patch, nu, mean, Linear());
        std::cout << "patch test nu = " << nu << (mean ? " mean dilatation" : " full") << ": nodal error " << e
                  << std::endl;
        CHECK(e < 1e-11);
      }

  const double q2 = tip_deflection(2, 0.4999, false), full = tip_deflection(1, 0.4999, false),
               bbar = tip_deflection(1, 0.4999, true);
  std::cout << "tip deflection at nu = 0.4999: Q2 " << q2 << ", Q1 full " << full << ", Q1 mean dilatation "
            << bbar << std::endl;
  CHECK(full < 0.5 * q2);                      // full Q1 locks
  CHECK(std::abs(bbar / q2 - 1) < 0.05);        // mean dilatation does not
  return test::finish();
}
