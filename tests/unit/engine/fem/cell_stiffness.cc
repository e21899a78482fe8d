// CellStiffness: elastic_cell_matrix() reused on translated cells.
// - On every mesh each cell's matrix equals the one computed from scratch
//   (a new FEValues on that cell alone) to round-off: on a globally refined
//   cube (Q1, Q2), on randomly distorted cells (nothing to reuse), and on a
//   ball under a degree-2 mapping (curved cells; deal.II's mapping of
//   degree 2 reports no translation, so nothing may be reused);
// - on the refined cube the matrix is computed once for all its cells, and
//   on the distorted mesh once per cell: the reuse happens exactly where
//   the cells are translations of each other;
// - on more than one thread deal.II stops looking for translations, and
//   every cell is computed.

#include <dualcontact/engine/fem/elasticity.h>

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include "../../check.h"

using namespace dealii;
using namespace dualcontact;

namespace
{
  const double G = 1.0, nu = 0.3;

  /**
   * Runs CellStiffness over @p tria's active cells; returns how many it
   * computed and checks each matrix against a fresh one.
   */
  template <int dim>
  unsigned int check_mesh(const Triangulation<dim> &tria, const Mapping<dim> &mapping,
                          const unsigned degree, const bool mean, const std::string &name)
  {
    const FESystem<dim>   fe(FE_Q<dim>(degree), dim);
    const QGauss<dim>     quadrature(degree + 1);
    CellStiffness<dim>    stiffness(mapping, fe, quadrature, G, nu, mean);
    double                worst = 0;
    for (const auto &cell : tria.active_cell_iterators())
      {
        const FullMatrix<double> &k = stiffness.of(cell);
        FEValues<dim> fresh(mapping, fe, quadrature, update_gradients | update_JxW_values);
        fresh.reinit(cell);
        FullMatrix<double> reference;
        elastic_cell_matrix(fresh, G, nu, mean, reference);
        double diff = 0, scale = 0;
        for (unsigned i = 0; i < k.m(); ++i)
          for (unsigned j = 0; j < k.n(); ++j)
            diff = std::max(diff, std::abs(k(i, j) - reference(i, j))),
            scale = std::max(scale, std::abs(reference(i, j)));
        worst = std::max(worst, diff / scale);
      }
    std::cout << name << ": " << tria.n_active_cells() << " cells, " << stiffness.n_computed()
              << " computed, largest relative difference " << worst << std::endl;
    CHECK(worst <= 1e-12);
    return stiffness.n_computed();
  }
} // namespace

int main()
{
  // As in dualcontact (one thread per rank): deal.II looks for translated
  // cells only when it runs on one thread.
  MultithreadInfo::set_thread_limit(1);
  {
    Triangulation<3> cube;
    GridGenerator::hyper_cube(cube);
    cube.refine_global(3);
    const MappingQ<3> linear(1);
    for (const unsigned degree : {1u, 2u})
      for (const bool mean : {false, true})
        CHECK(check_mesh(cube, linear, degree, mean, "cube, Q" + std::to_string(degree)) == 1);
  }
  {
    Triangulation<3> distorted;
    GridGenerator::hyper_cube(distorted);
    distorted.refine_global(2);
    GridTools::distort_random(0.2, distorted, false, 4711);
    const MappingQ<3> linear(1);
    CHECK(check_mesh(distorted, linear, 1, false, "distorted") == distorted.n_active_cells());
  }
  {
    Triangulation<2> ball;
    GridGenerator::hyper_ball(ball);
    ball.refine_global(3);
    const MappingQ<2> curved(2);
    CHECK(check_mesh(ball, curved, 2, false, "ball, degree-2 mapping") == ball.n_active_cells());
  }
  {
    // deal.II looks for translations only on one thread; on two every
    // cell is computed, still correctly.
    MultithreadInfo::set_thread_limit(2);
    Triangulation<3> cube;
    GridGenerator::hyper_cube(cube);
    cube.refine_global(2);
    const MappingQ<3> linear(1);
    CHECK(check_mesh(cube, linear, 1, false, "cube, two threads") == cube.n_active_cells());
  }
  return test::finish();
}
