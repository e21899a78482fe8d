#include <dualcontact/fem_mesh.h>
#include <dualcontact/input_error.h>

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <filesystem>
#include <fstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /** The block: |x1|, |x2| <= W/2 (or from 0 on symmetry planes), 0 <= x3 <= H. */
    template <int dim>
    void make_block(Triangulation<dim> &tria, const FiniteElementParameters &fe)
    {
      const double W = fe.block_width, H = fe.block_height;
      Point<dim>   lower, upper;
      std::vector<unsigned int> cells(dim);
      for (unsigned d = 0; d + 1 < dim; ++d)
        {
          const bool cut = (fe.symmetry == "half" && d == 0) || fe.symmetry == "quarter";
          lower[d]       = cut ? 0. : -W / 2;
          upper[d]       = W / 2;
          cells[d]       = std::max(1, int(std::round((upper[d] - lower[d]) / H)));
        }
      lower[dim - 1] = 0;
      upper[dim - 1] = H;
      cells[dim - 1] = 1;
      GridGenerator::subdivided_hyper_rectangle(tria, cells, lower, upper, /*colorize=*/true);
      // colorize: 2d numbers the faces x1-, x1+, x2-, x2+, ...; the last
      // direction is x3, whose lower face is the contact surface.
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const unsigned int c = face->boundary_id(), direction = c / 2;
              const bool         lower_side = (c % 2 == 0);
              unsigned int       id         = BoundaryId::free;
              if (direction == dim - 1)
                id = lower_side ? BoundaryId::contact : BoundaryId::fixed;
              else if (lower_side && lower[direction] == 0.)
                id = direction == 0 ? BoundaryId::symmetry_x : BoundaryId::symmetry_y;
              face->set_boundary_id(id);
            }
    }

    /** A half ball with its pole at the origin, curved side towards x3 < 0. */
    template <int dim>
    void make_hemisphere(Triangulation<dim> &tria, const double R)
    {
      GridGenerator::half_hyper_ball(tria, Point<dim>(), R);
      // deal.II cuts the ball by a plane normal to x1; turn the curved side
      // to face -x3, pole at the origin (a rotation: no cell is inverted).
      double mean_x = 0;
      for (const auto &cell : tria.active_cell_iterators())
        mean_x += cell->center()[0];
      const double s = mean_x > 0 ? 1. : -1.;
      GridTools::transform(
        [&](const Point<dim> &p) {
          Point<dim> q;
          if (dim == 3)
            q[0] = s * p[2], q[1] = p[1];
          else
            q[0] = s * p[1];
          q[dim - 1] = R - s * p[0];
          return q;
        },
        tria);
      Point<dim> centre;
      centre[dim - 1] = R;
      tria.set_all_manifold_ids_on_boundary(0);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const bool flat = std::abs(face->center()[dim - 1] - R) < 1e-10 * R;
              face->set_boundary_id(flat ? BoundaryId::fixed : BoundaryId::contact);
              if (flat)
                face->set_all_manifold_ids(numbers::flat_manifold_id);
            }
      tria.set_manifold(0, SphericalManifold<dim>(centre));
    }


    /** A solid circular cylinder standing on the axis, S_c its end x3 = 0. */
    void make_cylinder(Triangulation<3> &tria, const double radius, const double length)
    {
      GridGenerator::cylinder(tria, radius, length / 2);
      // deal.II's axis is x1 with ends x1 = -+length/2 (ids 1, 2); turn it
      // onto x3 with the end face id 1 at x3 = 0 (a rotation).
      GridTools::transform(
        [&](const Point<3> &p) { return Point<3>(-p[2], p[1], p[0] + length / 2); }, tria);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const double z = face->center()[2];
              face->set_boundary_id(std::abs(z) < 1e-10 * length ? BoundaryId::contact :
                                    std::abs(z - length) < 1e-10 * length ? BoundaryId::fixed :
                                                                             BoundaryId::free);
            }
    }
    template <int dim>
    void make_cylinder(Triangulation<dim> &, double, double)
    {
      throw std::logic_error("the cylinder is a 3d body");
    }

    template <int dim>
    void read_gmsh(Triangulation<dim> &tria, const FiniteElementParameters &fe,
                   const std::string &scene_file, const EntryLocator &locate)
    {
      const std::string entry = "Body/Finite element/Gmsh/Mesh file";
      std::filesystem::path file(fe.mesh_file);
      if (file.is_relative())
        file = std::filesystem::path(scene_file).parent_path() / file;
      std::ifstream in(file);
      if (!in)
        throw InputError(locate(entry) + ": entry '" + entry + "': cannot open the mesh file '" +
                         file.string() + "'");
      try
        {
          GridIn<dim> grid_in;
          grid_in.attach_triangulation(tria);
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          std::string reason = e.what();
          if (const auto *base = dynamic_cast<const ExceptionBase *>(&e))
            {
              std::ostringstream info;
              base->print_info(info);
              reason = info.str();
            }
          while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' '))
            reason.pop_back();
          const auto b = reason.find_first_not_of(" \n");
          throw InputError(locate(entry) + ": entry '" + entry + "': '" + file.string() +
                           "' is not a readable " + std::to_string(dim) +
                           "d gmsh mesh (" + (b == std::string::npos ? reason : reason.substr(b)) + ")");
        }
      const auto ids = tria.get_boundary_ids();
      auto has = [&](const unsigned id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
      for (const auto &[name, id] : {std::pair<std::string, unsigned>{"Contact boundary id", fe.contact_boundary_id},
                                     {"Fixed boundary id", fe.fixed_boundary_id}})
        if (!has(id))
          throw InputError(locate("Body/Finite element/Gmsh/" + name) + ": entry 'Body/Finite element/Gmsh/" +
                           name + "': the mesh '" + file.string() + "' has no boundary with id " +
                           std::to_string(id));
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const unsigned id = face->boundary_id();
              face->set_boundary_id(id == fe.contact_boundary_id ? BoundaryId::contact :
                                    id == fe.fixed_boundary_id   ? BoundaryId::fixed :
                                                                   BoundaryId::free);
            }
    }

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

  template <int dim>
  std::unique_ptr<parallel::TriangulationBase<dim>>
  make_body_mesh(const BodyParameters &body, const std::string &scene_file,
                 MPI_Comm comm, const EntryLocator &locate)
  {
    const FiniteElementParameters &fe = body.fe;
    std::unique_ptr<parallel::TriangulationBase<dim>> tria;
    if (body.model == "gmsh")
      {
        // An imported mesh is kept whole on every rank and partitioned by METIS.
        auto shared = std::make_unique<parallel::shared::Triangulation<dim>>(
          comm, Triangulation<dim>::limit_level_difference_at_vertices,
          /*allow_artificial_cells=*/true,
          parallel::shared::Triangulation<dim>::partition_metis);
        read_gmsh(*shared, fe, scene_file, locate);
        tria = std::move(shared);
      }
    else
      {
        // The coarse mesh is made serially, then handed to p4est.
        Triangulation<dim> coarse;
        if (body.model == "block")
          make_block(coarse, fe);
        else if (body.model == "cylinder")
          make_cylinder(coarse, fe.cylinder_radius, fe.cylinder_length);
        else
          make_hemisphere(coarse, fe.hemisphere_radius);
        auto distributed = std::make_unique<parallel::distributed::Triangulation<dim>>(
          comm, Triangulation<dim>::limit_level_difference_at_vertices);
        distributed->copy_triangulation(coarse);
        if (body.model == "hemisphere")
          {
            Point<dim> centre;
            centre[dim - 1] = fe.hemisphere_radius;
            distributed->set_manifold(0, SphericalManifold<dim>(centre));
          }
        if constexpr (dim == 3)
          if (body.model == "cylinder")
            distributed->set_manifold(0, CylindricalManifold<3>(2));
        tria = std::move(distributed);
      }
    refine_toward_stamp(*tria, fe);
    return tria;
  }

  template std::unique_ptr<parallel::TriangulationBase<2>>
  make_body_mesh<2>(const BodyParameters &, const std::string &, MPI_Comm, const EntryLocator &);
  template std::unique_ptr<parallel::TriangulationBase<3>>
  make_body_mesh<3>(const BodyParameters &, const std::string &, MPI_Comm, const EntryLocator &);
} // namespace dualcontact
