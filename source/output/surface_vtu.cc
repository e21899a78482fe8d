#include <dualcontact/output/files.h>
#include <dualcontact/output/surface_vtu.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/data_out.h>

#include <cmath>

namespace dualcontact
{
  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const std::vector<std::pair<std::string, const Vector<double> *>> &fields)
  {
    using namespace dealii;
    const unsigned int m = grid.cells_per_side();
    const double       half = 0.5 * grid.side();
    Triangulation<2>   tria;
    GridGenerator::subdivided_hyper_rectangle(tria, {m, m}, Point<2>(-half, -half),
                                              Point<2>(half, half));
    // Our cell numbering from each cell's centre, whatever deal.II's order.
    std::vector<unsigned int> ours(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<2> c = cell->center();
        const unsigned i = static_cast<unsigned>(std::floor((c[0] + half) / grid.cell_size()));
        const unsigned j = static_cast<unsigned>(std::floor((c[1] + half) / grid.cell_size()));
        ours[cell->active_cell_index()] = grid.index(i, j);
      }
    std::vector<Vector<double>> reordered;
    reordered.reserve(fields.size());
    for (const auto &field : fields)
      {
        Vector<double> v(tria.n_active_cells());
        for (unsigned int c = 0; c < v.size(); ++c)
          v[c] = (*field.second)[ours[c]];
        reordered.push_back(v);
      }
    DoFHandler<2> dof_handler(tria);
    FE_DGQ<2>     fe(0);
    dof_handler.distribute_dofs(fe);
    DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    for (unsigned int f = 0; f < fields.size(); ++f)
      data_out.add_data_vector(reordered[f], fields[f].first, DataOut<2>::type_cell_data);
    data_out.build_patches();
    write_file_atomically(path, [&](std::ostream &out) { data_out.write_vtu(out); });
  }
} // namespace dualcontact
