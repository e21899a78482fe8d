#include <dualcontact/engine/fem/mesh.h>
#include <dualcontact/engine/fem/size_estimate.h>

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    void refine_toward_stamp(Triangulation<dim> &tria, const FiniteElementParameters &fe)
    {
      tria.refine_global(fe.global_refinements);
      // p4est refines what each rank flags on its own cells; a shared mesh
      // must be flagged the same on every rank, so all its cells are looked at.
      const bool distributed =
        dynamic_cast<const parallel::distributed::Triangulation<dim> *>(&tria) != nullptr;
      for (unsigned int level = 0; level < fe.local_refinements; ++level)
        {
          for (const auto &cell : tria.active_cell_iterators())
            if ((cell->is_locally_owned() || !distributed) &&
                cell->center().norm() < fe.refinement_radius + 0.5 * cell->diameter())
              cell->set_refine_flag();
          tria.execute_coarsening_and_refinement();
        }
    }
  } // namespace

  MeshContext mesh_context(const SceneParameters &scene, const std::string &scene_file,
                           const EntryLocator &locate)
  {
    MeshContext context{scene_file, locate, scene.body.fe.symmetry};
    if (scene.loading.mode == LoadingMode::depth)
      context.depth = scene.loading.depth;
    return context;
  }

  template <int dim>
  BodySizeEstimate make_checked_coarse_mesh(Triangulation<dim> &coarse, const FiniteElementParameters &fe,
                                            const MeshContext &context, MPI_Comm comm)
  {
    fe.shape->make_coarse_mesh(coarse, context);
    // deal.II 9.4 refines simplices only all at once (no hanging nodes on
    // triangles and tetrahedra, nor the smoothing they need): a graded mesh
    // is gmsh's to make.
    if (coarse.all_reference_cells_are_simplex() && fe.local_refinements > 0)
      throw entry_error(context.locate, "Body/Finite element/Local refinements",
                        "a mesh of " + std::string(dim == 3 ? "tetrahedra" : "triangles") +
                          " is refined only globally: set it to 0 and grade the mesh in "
                          "gmsh (a Field towards the contact, doc/gmsh.md)");
    // A stamp as deep as the body passes through it: linear elasticity would
    // still give a force, and it would mean nothing. Refused before the mesh
    // is refined (the body's extent is its coarse vertices').
    double extent = 0;
    for (const auto &vertex : coarse.get_vertices())
      extent = std::max(extent, vertex[dim - 1]);
    if (context.depth >= extent)
      {
        std::ostringstream why;
        why << "the stamp would pass through the body: depth " << context.depth
            << " is not less than the body's extent " << extent << " along x3 (into the body)";
        throw entry_error(context.locate, "Loading/Depth", why.str());
      }
    const BodySizeEstimate estimate = estimate_body_size(coarse, fe);
    check_body_size(estimate, context, comm);
    return estimate;
  }

  template <int dim>
  BodySizeEstimate check_body_mesh(const FiniteElementParameters &fe, const MeshContext &context,
                                   MPI_Comm comm)
  {
    Triangulation<dim> coarse;
    return make_checked_coarse_mesh(coarse, fe, context, comm);
  }

  template <int dim>
  std::unique_ptr<parallel::TriangulationBase<dim>>
  make_body_mesh(const FiniteElementParameters &fe, const MeshContext &context, MPI_Comm comm)
  {
    const BodyShape &shape = *fe.shape;
    // The coarse mesh is made serially and checked first, then distributed.
    Triangulation<dim> coarse;
    make_checked_coarse_mesh(coarse, fe, context, comm);
    std::unique_ptr<parallel::TriangulationBase<dim>> tria;
    if (shape.imported())
      {
        // An imported mesh is kept whole on every rank and partitioned by
        // METIS; what it is made of decides how it may be smoothed.
        const bool simplex = coarse.all_reference_cells_are_simplex();
        auto       shared  = std::make_unique<parallel::shared::Triangulation<dim>>(
          comm,
          simplex ? Triangulation<dim>::none : Triangulation<dim>::limit_level_difference_at_vertices,
          /*allow_artificial_cells=*/true, parallel::shared::Triangulation<dim>::partition_metis);
        const auto [vertices, cells, faces] = GridTools::get_coarse_mesh_description(coarse);
        shared->create_triangulation(vertices, cells, faces);
        shape.attach_manifolds(*shared);
        tria = std::move(shared);
      }
    else
      {
        auto distributed = std::make_unique<parallel::distributed::Triangulation<dim>>(
          comm, Triangulation<dim>::limit_level_difference_at_vertices);
        distributed->copy_triangulation(coarse);
        shape.attach_manifolds(*distributed);
        tria = std::move(distributed);
      }
    refine_toward_stamp(*tria, fe);
    return tria;
  }

  template BodySizeEstimate check_body_mesh<2>(const FiniteElementParameters &, const MeshContext &, MPI_Comm);
  template BodySizeEstimate check_body_mesh<3>(const FiniteElementParameters &, const MeshContext &, MPI_Comm);
  template std::unique_ptr<parallel::TriangulationBase<2>>
  make_body_mesh<2>(const FiniteElementParameters &, const MeshContext &, MPI_Comm);
  template std::unique_ptr<parallel::TriangulationBase<3>>
  make_body_mesh<3>(const FiniteElementParameters &, const MeshContext &, MPI_Comm);
} // namespace dualcontact
