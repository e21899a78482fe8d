// FemDiscretization::rows_come_in_nodes(), the layout ML's 'PDE equations'
// = dim assumes (the AMG of 'AMG modes = translations' aggregates nodes):
//  - on Q1 and Q2 blocks in 2D and 3D and on P1 and P2 tetrahedra it holds,
//    and where it holds the owned rows dim l, ..., dim l + dim - 1 are the
//    components 0, ..., dim - 1 of one support point (checked from the
//    support points, not from the numbering);
//  - numbered component by component it does not hold, and says so.

#include <dualcontact/engine/fem/discretization.h>
#include <dualcontact/parameters/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include "../../check.h"
#include "scene_entries.h"

using namespace dualcontact;
using namespace dealii;

namespace
{
  const EntryLocator locate = [](const std::string &e) { return e; };

  using test::scene_with;

  /** Whether each run of dim owned rows is one support point's components 0..dim-1. */
  template <int dim>
  bool rows_are_nodes(const FemDiscretization<dim> &space)
  {
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(*space.mapping, space.dof_handler, support);
    std::map<types::global_dof_index, unsigned int> component;
    std::vector<types::global_dof_index>            dofs(space.fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            component[dofs[i]] = space.fe.system_to_component_index(i).first;
        }
    for (unsigned int l = 0; l < space.owned.n_elements(); ++l)
      {
        const auto dof = space.owned.nth_index_in_set(l);
        const auto first = space.owned.nth_index_in_set(l - l % dim);
        if (component[dof] != l % dim || support[dof].distance(support[first]) > 1e-12)
          return false;
      }
    return true;
  }

  template <int dim>
  void check(const std::string &name, const SceneParameters &scene, const std::string &scene_file)
  {
    FemDiscretization<dim> space(scene.body.fe, MeshContext{scene_file, locate, Symmetry::none},
                                 MPI_COMM_WORLD, 1., 0.3);
    const bool held = space.rows_come_in_nodes();
    std::cout << name << ": " << space.dof_handler.n_dofs() << " dofs, rows in nodes: " << held
              << std::endl;
    CHECK(held);
    CHECK(rows_are_nodes(space));
    DoFRenumbering::component_wise(space.dof_handler);
    space.owned = space.dof_handler.locally_owned_dofs();
    const bool held_after = space.rows_come_in_nodes();
    std::cout << name << " numbered by component: rows in nodes: " << held_after << std::endl;
    CHECK(!held_after);
    CHECK(!rows_are_nodes(space));
  }

  SceneParameters block(const unsigned int dimension, const unsigned int degree)
  {
    return scene_with({{"Body/Model", "block"},
                       {"Body/Finite element/Dimension", std::to_string(dimension)},
                       {"Body/Finite element/Degree", std::to_string(degree)},
                       {"Body/Finite element/Global refinements", "2"},
                       {"Body/Finite element/Local refinements", "1"}});
  }

  SceneParameters tetrahedra(const unsigned int degree)
  {
    return scene_with({{"Body/Model", "gmsh"},
                       {"Body/Finite element/Degree", std::to_string(degree)},
                       {"Body/Finite element/Global refinements", "0"},
                       {"Body/Finite element/Local refinements", "0"},
                       {"Body/Finite element/Gmsh/Mesh file", "meshes/tet_block.geo"},
                       {"Body/Finite element/Gmsh/Mesh size factor", "2"}});
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int degree : {1u, 2u})
    {
      const std::string q = "Q" + std::to_string(degree);
      check<2>(q + " block, 2D", block(2, degree), "");
      check<3>(q + " block, 3D", block(3, degree), "");
      check<3>("P" + std::to_string(degree) + " tetrahedra", tetrahedra(degree),
               DUALCONTACT_SOURCE_DIR "/prm/scene.prm");
    }
  return test::finish();
}
