#include <dualcontact/engine/fem/mesh_checks.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_q.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    std::string where(const Point<dim> &x)
    {
      std::ostringstream s;
      s.precision(4);
      s << "(";
      for (unsigned d = 0; d < dim; ++d)
        s << (d ? ", " : "") << x[d];
      s << ")";
      return s.str();
    }

    /**
     * The first cell whose Jacobian determinant at a vertex, relative to its
     * diameter^dim, is not positive: a degenerate cell (no volume) or a
     * tangled one (the determinant changes sign), whichever orientation
     * deal.II gave the cell on reading. None: an empty string.
     */
    template <int dim>
    std::string bad_cell(const Triangulation<dim> &tria, const bool simplex)
    {
      const ReferenceCell reference =
        simplex ? ReferenceCells::get_simplex<dim>() : ReferenceCells::get_hypercube<dim>();
      std::vector<Point<dim>> vertices;
      for (const unsigned v : reference.vertex_indices())
        vertices.push_back(reference.template vertex<dim>(v));
      const Quadrature<dim>         at_vertices(vertices, std::vector<double>(vertices.size(), 1.));
      std::unique_ptr<Mapping<dim>> mapping;
      if (simplex)
        mapping = std::make_unique<MappingFE<dim>>(FE_SimplexP<dim>(1));
      else
        mapping = std::make_unique<MappingQ<dim>>(1);
      const FE_Nothing<dim> nothing(reference);
      FEValues<dim>         fv(*mapping, nothing, at_vertices, update_jacobians);
      for (const auto &cell : tria.active_cell_iterators())
        {
          fv.reinit(cell);
          const double scale = std::pow(cell->diameter(), dim);
          double       low = std::numeric_limits<double>::max(), high = -low;
          for (unsigned q = 0; q < vertices.size(); ++q)
            {
              const double j = determinant(Tensor<2, dim>(fv.jacobian(q))) / scale;
              low = std::min(low, j), high = std::max(high, j);
            }
          if (!(low > 1e-12))
            return (high > 1e-12 ? "a tangled cell (its Jacobian changes sign; gmsh: Mesh.Optimize, "
                                   "or remesh)" :
                                   "a degenerate cell (no volume)") +
                   std::string(" at ") + where(cell->center());
        }
      return "";
    }
  } // namespace

  template <int dim>
  void check_imported_mesh(const Triangulation<dim> &tria, const std::string &file,
                           const EntryLocator &locate, const std::string &entry)
  {
    const std::string mesh = "the mesh '" + file + "'";
    if (tria.n_active_cells() == 0)
      throw entry_error(locate, entry, mesh + " has no " + std::to_string(dim) + "d cells");
    const bool simplex = tria.all_reference_cells_are_simplex();
    if (!simplex && !tria.all_reference_cells_are_hyper_cube())
      throw entry_error(locate, entry,
                        mesh + " has prisms, pyramids or a mix of element types; it must be all " +
                          (dim == 3 ? "tetrahedra or all hexahedra" : "triangles or all quadrilaterals") +
                          " (gmsh: Mesh.RecombineAll = 1 for hexahedra, 0 for tetrahedra)");

    if (const std::string cell = bad_cell(tria, simplex); !cell.empty())
      throw entry_error(locate, entry, mesh + " has " + cell);

    // Two nodes at one point: the cells on either side are not connected,
    // a crack the solver would not see. Compared on a grid far below the
    // smallest cell, so only coincident nodes match.
    double smallest = std::numeric_limits<double>::max();
    for (const auto &cell : tria.active_cell_iterators())
      smallest = std::min(smallest, cell->minimum_vertex_distance());
    const double                         grid = 1e-8 * smallest;
    std::map<std::array<long long, dim>, unsigned> seen;
    const auto                          &vertices = tria.get_vertices();
    const std::vector<bool>              used     = tria.get_used_vertices();
    for (unsigned v = 0; v < vertices.size(); ++v)
      if (used[v])
        {
          std::array<long long, dim> key;
          for (unsigned d = 0; d < dim; ++d)
            key[d] = std::llround(vertices[v][d] / grid);
          if (!seen.emplace(key, v).second)
            throw entry_error(locate, entry,
                              mesh + " has two nodes at " + where(vertices[v]) +
                                ": the cells on either side are not joined (gmsh: Coherence Mesh, "
                                "or Geometry.Tolerance)");
        }

  }

  template void check_imported_mesh<2>(const Triangulation<2> &, const std::string &,
                                       const EntryLocator &, const std::string &);
  template void check_imported_mesh<3>(const Triangulation<3> &, const std::string &,
                                       const EntryLocator &, const std::string &);
} // namespace dualcontact
