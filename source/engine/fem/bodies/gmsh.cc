#include <dualcontact/engine/fem/body_pose.h>
#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/engine/fem/cad_boundary.h>
#include <dualcontact/engine/fem/mesh_checks.h>
#include <dualcontact/engine/fem/msh_text.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_in.h>

#include <gmsh.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Body/Finite element/Gmsh/";

    /** A gmsh .msh mesh whose physical tags name S_c and S_u. */
    class GmshBody : public BodyShape
    {
    public:
      GmshBody(ParameterHandler &prm, const EntryLocator &locate)
      {
        prm.enter_subsection("Gmsh");
        mesh_file   = prm.get("Mesh file");
        contact_tag = prm.get_integer("Contact boundary id");
        fixed_tag   = prm.get_integer("Fixed boundary id");
        size_factor = prm.get_double("Mesh size factor");
        pose.parse(prm, locate, section);
        use_cad = prm.get_bool("CAD manifold");
        prm.leave_subsection();
        require(!use_cad || pose.identity(), locate, section + "CAD manifold",
                "the CAD model is not moved with the mesh: give no First contact point "
                "or Contact direction with it (place the geometry in the .geo instead)");
        require(!use_cad || std::filesystem::path(mesh_file).extension() == ".geo", locate,
                section + "CAD manifold", "needs a .geo (its OpenCASCADE model), not a mesh file");
        require(contact_tag != fixed_tag, locate, section + "Fixed boundary id",
                "must differ from the contact boundary id");
        require(!mesh_file.empty(), locate, section + "Mesh file", "a gmsh body needs a mesh file");
      }

      static void declare(ParameterHandler &prm)
      {
        prm.enter_subsection("Gmsh");
        prm.declare_entry("Mesh file", "", Patterns::Anything(),
                          "A gmsh .msh file (format 2 or 4), or a gmsh geometry .geo "
                          "that gmsh's library meshes at the start of the run; "
                          "relative to the scene file's directory unless absolute. "
                          "Physical tags become boundary ids; the mesh is all "
                          "hexahedra or all tetrahedra (quadrilaterals or triangles "
                          "in 2d).");
        prm.declare_entry("Contact boundary id", "1", Patterns::Integer(0, 255),
                          "[-] Physical tag of the candidate contact surface S_c.");
        prm.declare_entry("Fixed boundary id", "2", Patterns::Integer(0, 255),
                          "[-] Physical tag of the fixed surface S_u (u = 0).");
        prm.declare_entry("Mesh size factor", "1", Patterns::Double(1e-3, 1e3),
                          "[-] For a .geo: gmsh's Mesh.MeshSizeFactor, every element "
                          "size of the geometry times this (0.5 halves them); the "
                          "accuracy against cost dial of an imported body.");
        BodyPose::declare(prm);
        prm.declare_entry("CAD manifold", "false", Patterns::Bool(),
                          "For a 3d .geo made with gmsh's OpenCASCADE kernel: the nodes "
                          "that refinement adds on the boundary go onto the closest "
                          "point of the CAD surfaces, so curved faces stay curved "
                          "(and a quadratic geometry mapping follows them).");
        prm.leave_subsection();
      }

      bool imported() const override { return true; }
      void attach_manifolds(Triangulation<2> &t) const override { cad.attach(t); }
      void attach_manifolds(Triangulation<3> &t) const override { cad.attach(t); }
      unsigned int mapping_degree(const unsigned int) const override { return use_cad ? 2 : 1; }
      void make_coarse_mesh(Triangulation<2> &t, const MeshContext &c) const override { read(t, c); }
      void make_coarse_mesh(Triangulation<3> &t, const MeshContext &c) const override { read(t, c); }

    private:
      std::string  mesh_file;
      unsigned int contact_tag, fixed_tag;
      double       size_factor;
      BodyPose     pose;
      bool         use_cad;
      mutable CadBoundary cad; ///< filled when the .geo is meshed

      template <int dim>
      void read(Triangulation<dim> &tria, const MeshContext &context) const
      {
        const std::string     entry = section + "Mesh file";
        std::filesystem::path file(mesh_file);
        if (file.is_relative())
          file = std::filesystem::path(context.scene_file).parent_path() / file;
        if (!std::ifstream(file))
          throw entry_error(context.locate, entry,
                            "cannot open the mesh file '" + file.string() + "'");
        const std::string text =
          file.extension() == ".geo" ? mesh_geometry<dim>(file, context) : text_of(file);
        // deal.II's reader trusts the counts it reads: a damaged file would
        // reserve memory for them or fail with a misleading message.
        if (const std::string problem = msh_text_problem(text); !problem.empty())
          throw entry_error(context.locate, entry,
                            "'" + file.string() + "' is not a readable " + std::to_string(dim) +
                              "d gmsh mesh: " + problem);
        std::istringstream in(text);
        try
          {
            GridIn<dim> grid_in;
            grid_in.attach_triangulation(tria);
            grid_in.read_msh(in);
          }
        catch (const std::exception &e)
          {
            const std::string why = reason(e);
            // A mesh without cells of the scene's dimension: the body has no
            // physical volume, or the file is a mesh of lower dimension.
            if (why.find("did not find any cells") != std::string::npos ||
                why.find("not find any") != std::string::npos)
              throw entry_error(context.locate, entry,
                                "'" + file.string() + "' has no " + std::to_string(dim) +
                                  "d cells: give the body a Physical " +
                                  (dim == 3 ? "Volume" : "Surface") +
                                  " in gmsh, or set Body/Finite element/Dimension to the mesh's");
            throw entry_error(context.locate, entry,
                              "'" + file.string() + "' is not a readable " + std::to_string(dim) +
                                "d gmsh mesh (" + why + ")");
          }
        check_imported_mesh(tria, file.string(), context.locate, entry);
        pose.apply(tria, context.locate);
        cad.mark_boundary(tria);
        const auto ids = tria.get_boundary_ids();
        for (const auto &[name, id] : {std::pair<std::string, unsigned>{"Contact boundary id", contact_tag},
                                       {"Fixed boundary id", fixed_tag}})
          if (std::find(ids.begin(), ids.end(), id) == ids.end())
            throw entry_error(context.locate, section + name,
                              "the mesh '" + file.string() + "' has no boundary with id " +
                                std::to_string(id) + " (a Physical " +
                                (dim == 3 ? "Surface" : "Curve") + " with this tag)");
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                const unsigned id = face->boundary_id();
                face->set_boundary_id(id == contact_tag ? BoundaryId::contact :
                                      id == fixed_tag   ? BoundaryId::fixed :
                                                          BoundaryId::free);
              }
      }

      static std::string text_of(const std::filesystem::path &file)
      {
        std::ifstream      in(file);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
      }

      /**
       * A gmsh geometry meshed by gmsh's library in this process, as the
       * text of a .msh (format 2.2). Every rank meshes it alike (gmsh is
       * deterministic on one thread), so every rank has the whole mesh, as
       * for a .msh file, and a failure is the same error on every rank.
       */
      template <int dim>
      std::string mesh_geometry(const std::filesystem::path &geo, const MeshContext &context) const
      {
        const std::filesystem::path msh =
          std::filesystem::temp_directory_path() /
          ("dualcontact-" + std::to_string(::getpid()) + "-" + geo.stem().string() + ".msh");
        // gmsh itself is silenced; a large geometry takes a while: say so.
        const bool root  = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
        const auto start = std::chrono::steady_clock::now();
        if (root)
          std::cout << "  meshing " << geo.string() << " with gmsh (size factor " << size_factor << ") ..."
                    << std::endl;
        std::string error;
        try
          {
            gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
            gmsh::option::setNumber("General.Terminal", 0);
            gmsh::option::setNumber("General.NumThreads", 1);
            gmsh::open(geo.string());
            gmsh::option::setNumber("Mesh.MeshSizeFactor", size_factor);
            gmsh::model::mesh::generate(dim);
            gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
            gmsh::write(msh.string());
            if (use_cad && dim == 3)
              cad = CadBoundary::from_open_gmsh_model(msh.string() + ".step");
          }
        catch (const std::runtime_error &e)
          {
            gmsh::logger::getLastError(error);
            if (error.empty())
              error = e.what();
          }
        catch (...)
          {
            gmsh::logger::getLastError(error);
            if (error.empty())
              error = "gmsh failed";
          }
        if (error.empty())
          gmsh::logger::getLastError(error);
        gmsh::finalize();
        std::string text = error.empty() ? text_of(msh) : "";
        std::error_code ignored;
        std::filesystem::remove(msh, ignored);
        if (!error.empty() || text.empty())
          throw entry_error(context.locate, section + "Mesh file",
                            "gmsh could not mesh '" + geo.string() + "': " +
                              (error.empty() ? "it wrote no mesh" : error));
        if (root)
          std::cout << "  meshed in "
                    << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                    << " s" << std::endl;
        return text;
      }

      /** deal.II's message alone, on one line, without its stack trace. */
      static std::string reason(const std::exception &e)
      {
        std::string text = e.what();
        if (const auto *base = dynamic_cast<const ExceptionBase *>(&e))
          {
            std::ostringstream info;
            base->print_info(info);
            text = info.str();
          }
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
          text.pop_back();
        const auto b = text.find_first_not_of(" \n");
        return b == std::string::npos ? text : text.substr(b);
      }
    };
  } // namespace

  void register_gmsh(BodyShapeRegistry &registry)
  {
    registry.add({"gmsh", "a mesh file with physical tags as boundary ids",
                  [](ParameterHandler &prm, const EntryLocator &locate) {
                    return std::make_unique<GmshBody>(prm, locate);
                  },
                  GmshBody::declare});
  }
} // namespace dualcontact
