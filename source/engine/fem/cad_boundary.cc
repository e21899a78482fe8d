#include <dualcontact/engine/fem/cad_boundary.h>

#include <deal.II/opencascade/manifold_lib.h>
#include <deal.II/opencascade/utilities.h>

#include <TopoDS_Shape.hxx>
#include <cstdio>
#include <fcntl.h>
#include <unistd.h>
#include <gmsh.h>
#include <stdexcept>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /**
     * Standard output sent to /dev/null while it lives: OpenCASCADE's STEP
     * writer and reader print pages of banners there, whatever gmsh's
     * terminal option says.
     */
    class QuietStandardOutput
    {
    public:
      QuietStandardOutput()
      {
        std::fflush(stdout);
        saved = ::dup(1);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved >= 0 && null >= 0)
          ::dup2(null, 1);
        if (null >= 0)
          ::close(null);
      }
      ~QuietStandardOutput()
      {
        std::fflush(stdout);
        if (saved >= 0)
          ::dup2(saved, 1), ::close(saved);
      }

    private:
      int saved = -1;
    };
  } // namespace

  CadBoundary CadBoundary::from_open_gmsh_model(const std::filesystem::path &scratch)
  {
    const QuietStandardOutput quiet;
    std::vector<std::pair<int, int>> volumes;
    gmsh::model::getEntities(volumes, 3);
    if (volumes.empty())
      throw std::runtime_error("the geometry has no volumes for a CAD model");
    gmsh::write(scratch.string());
    CadBoundary cad;
    try
      {
        // STEP is written in the geometry's own units: no scaling.
        cad.shape = std::make_shared<const TopoDS_Shape>(OpenCASCADE::read_STEP(scratch.string(), 1.0));
      }
    catch (...)
      {
        std::error_code ignored;
        std::filesystem::remove(scratch, ignored);
        throw std::runtime_error("OpenCASCADE could not read the CAD model gmsh wrote");
      }
    std::error_code ignored;
    std::filesystem::remove(scratch, ignored);
    return cad;
  }

  template <int dim>
  void CadBoundary::mark_boundary(Triangulation<dim> &tria) const
  {
    // Face by face, with the face's edges: deal.II 9.4's
    // set_all_manifold_ids_on_boundary() does not handle triangular faces.
    if (dim == 3 && shape)
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              face->set_manifold_id(manifold);
              if constexpr (dim == 3)
                for (unsigned l = 0; l < face->n_lines(); ++l)
                  face->line(l)->set_manifold_id(manifold);
            }
  }

  template <int dim>
  void CadBoundary::attach(Triangulation<dim> &tria) const
  {
    if constexpr (dim == 3)
      if (shape)
        // The closest point of the CAD model: a point between two nodes of
        // one face goes to that face even near an edge of the model.
        tria.set_manifold(manifold, OpenCASCADE::NormalProjectionManifold<3, 3>(*shape));
  }

  template void CadBoundary::mark_boundary<2>(Triangulation<2> &) const;
  template void CadBoundary::mark_boundary<3>(Triangulation<3> &) const;
  template void CadBoundary::attach<2>(Triangulation<2> &) const;
  template void CadBoundary::attach<3>(Triangulation<3> &) const;
} // namespace dualcontact
