#include <dualcontact/output/files.h>
#include <dualcontact/output/surface_vtu.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/data_out.h>

#include <cmath>

namespace dualcontact
{
  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const SurfaceScalarFields &fields, const SurfaceVectorFields &vectors)
  {
    using namespace dealii;
    const unsigned int m = grid.cells_per_side();
    const double       half = 0.5 * grid.side();
    // The grid as a surface in 3d (x3 = 0), so that vectors have three
    // components and ParaView can warp the surface by the displacement.
    Triangulation<2> flat;
    GridGenerator::subdivided_hyper_rectangle(flat, {m, m}, Point<2>(-half, -half),
                                              Point<2>(half, half));
    Triangulation<2, 3> tria;
    GridGenerator::flatten_triangulation(flat, tria);
    // Our cell numbering from each cell's centre, whatever deal.II's order.
    std::vector<unsigned int> ours(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<3> c = cell->center();
        const unsigned i = static_cast<unsigned>(std::floor((c[0] + half) / grid.cell_size()));
        const unsigned j = static_cast<unsigned>(std::floor((c[1] + half) / grid.cell_size()));
        ours[cell->active_cell_index()] = grid.index(i, j);
      }
    // Every field a component of one piecewise-constant FESystem, so that
    // names and vector components travel together in one data vector.
    std::vector<std::string>                                              names;
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds;
    std::vector<const Vector<double> *>                                   sources;
    for (const auto &[name, values] : fields)
      {
        names.push_back(name);
        kinds.push_back(DataComponentInterpretation::component_is_scalar);
        sources.push_back(values);
      }
    for (const auto &[name, components] : vectors)
      for (const Vector<double> *values : components)
        {
          names.push_back(name);
          kinds.push_back(DataComponentInterpretation::component_is_part_of_vector);
          sources.push_back(values);
        }
    const FESystem<2, 3> fe(FE_DGQ<2, 3>(0), sources.size());
    DoFHandler<2, 3>  dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    Vector<double>                       data(dof_handler.n_dofs());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          data[dofs[i]] = (*sources[fe.system_to_component_index(i).first])[ours[cell->active_cell_index()]];
      }
    DataOut<2, 3> data_out;
    data_out.attach_dof_handler(dof_handler);
    data_out.add_data_vector(data, names, DataOut<2, 3>::type_dof_data, kinds);
    data_out.build_patches();
    write_file_atomically(path, [&](std::ostream &out) { data_out.write_vtu(out); });
  }
} // namespace dualcontact
