#include <dualcontact/engine/fem/body_shape.h>

#include <deal.II/grid/grid_in.h>

#include <filesystem>
#include <fstream>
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
        prm.leave_subsection();
        require(contact_tag != fixed_tag, locate, section + "Fixed boundary id",
                "must differ from the contact boundary id");
        require(!mesh_file.empty(), locate, section + "Mesh file", "a gmsh body needs a mesh file");
      }

      static void declare(ParameterHandler &prm)
      {
        prm.enter_subsection("Gmsh");
        prm.declare_entry("Mesh file", "", Patterns::Anything(),
                          "A gmsh .msh file (format 2 or 4), relative to the scene "
                          "file's directory unless absolute; physical tags become "
                          "boundary ids.");
        prm.declare_entry("Contact boundary id", "1", Patterns::Integer(0, 255),
                          "[-] Physical tag of the candidate contact surface S_c.");
        prm.declare_entry("Fixed boundary id", "2", Patterns::Integer(0, 255),
                          "[-] Physical tag of the fixed surface S_u (u = 0).");
        prm.leave_subsection();
      }

      bool imported() const override { return true; }
      void make_coarse_mesh(Triangulation<2> &t, const MeshContext &c) const override { read(t, c); }
      void make_coarse_mesh(Triangulation<3> &t, const MeshContext &c) const override { read(t, c); }

    private:
      std::string  mesh_file;
      unsigned int contact_tag, fixed_tag;

      template <int dim>
      void read(Triangulation<dim> &tria, const MeshContext &context) const
      {
        const std::string     entry = section + "Mesh file";
        std::filesystem::path file(mesh_file);
        if (file.is_relative())
          file = std::filesystem::path(context.scene_file).parent_path() / file;
        std::ifstream in(file);
        if (!in)
          throw entry_error(context.locate, entry,
                            "cannot open the mesh file '" + file.string() + "'");
        try
          {
            GridIn<dim> grid_in;
            grid_in.attach_triangulation(tria);
            grid_in.read_msh(in);
          }
        catch (const std::exception &e)
          {
            throw entry_error(context.locate, entry,
                              "'" + file.string() + "' is not a readable " + std::to_string(dim) +
                                "d gmsh mesh (" + reason(e) + ")");
          }
        const auto ids = tria.get_boundary_ids();
        for (const auto &[name, id] : {std::pair<std::string, unsigned>{"Contact boundary id", contact_tag},
                                       {"Fixed boundary id", fixed_tag}})
          if (std::find(ids.begin(), ids.end(), id) == ids.end())
            throw entry_error(context.locate, section + name,
                              "the mesh '" + file.string() + "' has no boundary with id " +
                                std::to_string(id));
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
