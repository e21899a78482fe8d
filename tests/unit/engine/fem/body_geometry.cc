// The bodies are the shapes they claim to be, and the surface maps stay
// exact inverses on every element family:
//  - the built-in hemisphere is a half ball: its volume tends to 2 pi R^3 / 3
//    and its curved surface S_c to 2 pi R^2 under refinement, at second order
//    or better (curved Q2 mapping);
//  - a gmsh geometry meshed into tetrahedra (P1 and P2): the lumped areas of
//    S_c add up to the face's area (9), every node's area is positive (the
//    HRZ lumping of quadratic triangles), and stiffness(compliance(p)) = p;
//  - a curved surface of a .geo stays on its CAD model under refinement
//    (CAD manifold), and does not without it.

#include <dualcontact/engine/fem/surface_operator.h>
#include <dualcontact/parameters/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>

#include "../../check.h"
#include "scene_entries.h"

using namespace dualcontact;
using namespace dealii;

namespace
{
  const EntryLocator locate = [](const std::string &e) { return e; };

  using test::scene_with;

  /** Volume and S_c area of the hemisphere after @p refinements, with a Q2 mapping. */
  std::pair<double, double> hemisphere_measures(const unsigned refinements)
  {
    const SceneParameters scene =
      scene_with({{"Body/Model", "hemisphere"},
                  {"Body/Finite element/Global refinements", std::to_string(refinements)},
                  {"Body/Finite element/Local refinements", "0"}});
    const auto tria = make_body_mesh<3>(scene.body.fe, MeshContext{"", locate, Symmetry::none},
                                        MPI_COMM_WORLD);
    const MappingQ<3> mapping(2);
    const double      volume = GridTools::volume(*tria, mapping);
    const QGauss<2>   q(3);
    FE_Nothing<3>     nothing;
    FEFaceValues<3>   fv(mapping, nothing, q, update_JxW_values);
    double            area = 0;
    for (const auto &cell : tria->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              fv.reinit(cell, f);
              for (unsigned i = 0; i < q.size(); ++i)
                area += fv.JxW(i);
            }
    return {volume, Utilities::MPI::sum(area, MPI_COMM_WORLD)};
  }

  void check_hemisphere()
  {
    const double volume = 2 * M_PI / 3, area = 2 * M_PI;
    double       last_volume_error = 0, last_area_error = 0;
    for (unsigned r = 1; r <= 3; ++r)
      {
        const auto [v, a]      = hemisphere_measures(r);
        const double ev = std::abs(v - volume) / volume, ea = std::abs(a - area) / area;
        std::cout << "hemisphere, " << r << " refinements: volume " << v << " (error " << ev
                  << "), S_c area " << a << " (error " << ea << ")" << std::endl;
        CHECK(ev < 2e-3 && ea < 2e-3);
        if (r > 1)
          {
            std::cout << "  rates " << std::log2(last_volume_error / ev) << ", "
                      << std::log2(last_area_error / ea) << std::endl;
            CHECK(ev < last_volume_error / 4 && ea < last_area_error / 4);
          }
        last_volume_error = ev, last_area_error = ea;
      }
  }

  void check_tetrahedra(const unsigned degree)
  {
    const std::string dir = DUALCONTACT_SOURCE_DIR "/prm/";
    const SceneParameters scene =
      scene_with({{"Body/Model", "gmsh"},
                  {"Body/Finite element/Degree", std::to_string(degree)},
                  {"Body/Finite element/Global refinements", "0"},
                  {"Body/Finite element/Local refinements", "0"},
                  {"Body/Finite element/Linear solver tolerance", "1e-12"},
                  {"Body/Finite element/Gmsh/Mesh file", "meshes/tet_block.geo"},
                  {"Body/Finite element/Gmsh/Mesh size factor", "2"}});
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    FemSurfaceOperator<3> body(scene.body.fe, MeshContext{dir + "scene.prm", locate, Symmetry::none},
                               MPI_COMM_WORLD, 1., 0.3, timer);
    const unsigned n = body.n_points();
    double         total = 0, smallest = 1e300;
    for (unsigned k = 0; k < n; ++k)
      total += body.point_areas()[k], smallest = std::min(smallest, body.point_areas()[k]);
    std::cout << body.element_name() << ": " << n << " contact nodes, S_c area " << total
              << ", smallest node area " << smallest << std::endl;
    CHECK(body.element_name() == "P" + std::to_string(degree) + " tetrahedra");
    // S_c, the face x3 = 0, meets only free sides: every node is free.
    CHECK(std::abs(total - 9) < 1e-9);
    CHECK(smallest > 0);

    // Keep every point: the consistent mass of quadratic triangles is built.
    std::vector<unsigned> all(n);
    for (unsigned k = 0; k < n; ++k)
      all[k] = k;
    body.restrict_contact_points(all, std::vector<bool>(all.size(), false));
    SurfaceField    p_field(n, 1), w_field, p2_field(n, 1);
    Vector<double> &p = p_field.values();
    for (unsigned k = 0; k < n; ++k)
      p[k] = -1. - 0.5 * std::sin(3. * k);
    body.compliance(p_field, w_field);
    body.stiffness(w_field, p2_field);
    Vector<double> diff = p2_field.values();
    diff -= p;
    std::cout << "  |stiffness(compliance(p)) - p| / |p| = " << diff.l2_norm() / p.l2_norm() << std::endl;
    CHECK(diff.l2_norm() < 1e-7 * p.l2_norm());

  }

  /**
   * The largest distance of a boundary vertex from the cylinder's surface
   * (radius 1, caps z = 0 and z = 1) after @p refinements global levels.
   */
  double distance_from_cylinder(const bool cad, const unsigned refinements)
  {
    const SceneParameters scene =
      scene_with({{"Body/Model", "gmsh"},
                  {"Body/Finite element/Global refinements", std::to_string(refinements)},
                  {"Body/Finite element/Local refinements", "0"},
                  {"Body/Finite element/Gmsh/Mesh file", "cylinder_cad.geo"},
                  {"Body/Finite element/Gmsh/CAD manifold", cad ? "true" : "false"}});
    const std::string here = DUALCONTACT_SOURCE_DIR "/tests/unit/engine/fem/scene.prm";
    const auto        tria =
      make_body_mesh<3>(scene.body.fe, MeshContext{here, locate, Symmetry::none}, MPI_COMM_WORLD);
    double worst = 0;
    for (const auto &cell : tria->active_cell_iterators())
      for (const unsigned f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          for (const unsigned v : cell->face(f)->vertex_indices())
            {
              const Point<3> x = cell->face(f)->vertex(v);
              const double   r = std::hypot(x[0], x[1]);
              worst = std::max(worst, std::min({std::abs(r - 1), std::abs(x[2]), std::abs(x[2] - 1)}));
            }
    return worst;
  }

  void check_cad_manifold()
  {
    for (unsigned r = 1; r <= 2; ++r)
      {
        const double with = distance_from_cylinder(true, r), without = distance_from_cylinder(false, r);
        std::cout << "cylinder from a .geo, " << r << " global refinements: boundary vertices "
                  << with << " (CAD manifold) and " << without << " (none) off the surface" << std::endl;
        CHECK(with < 1e-6);
        CHECK(without > 1e-3);
      }
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check_hemisphere();
  check_tetrahedra(1);
  check_tetrahedra(2);
  check_cad_manifold();
  return test::finish();
}
