#include <dualcontact/engine/fem/body_shape.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <cmath>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /** A solid circular cylinder on the x3 axis, S_c its end x3 = 0, fixed at the other. */
    class Cylinder : public BodyShape
    {
    public:
      Cylinder(ParameterHandler &prm, const EntryLocator &)
      {
        prm.enter_subsection("Cylinder");
        radius = prm.get_double("Radius");
        length = prm.get_double("Length");
        prm.leave_subsection();
      }

      static void declare(ParameterHandler &prm)
      {
        prm.enter_subsection("Cylinder");
        prm.declare_entry("Radius", "1.5", Patterns::Double(0), "[L] Radius of the cylinder.");
        prm.declare_entry("Length", "2", Patterns::Double(0), "[L] Its length along x3.");
        prm.leave_subsection();
      }

      bool supports_dimension(const unsigned int dim) const override { return dim == 3; }

      void make_coarse_mesh(Triangulation<2> &, const MeshContext &) const override
      {
        throw std::logic_error("the cylinder is a 3d body"); // refused when the scene is read
      }

      void make_coarse_mesh(Triangulation<3> &tria, const MeshContext &) const override
      {
        GridGenerator::cylinder(tria, radius, length / 2);
        // deal.II's axis is x1 with ends x1 = -+length/2; turn it onto x3
        // with one end face at x3 = 0 (a rotation).
        GridTools::transform(
          [&](const Point<3> &p) { return Point<3>(-p[2], p[1], p[0] + length / 2); }, tria);
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                const double z = face->center()[2];
                face->set_boundary_id(std::abs(z) < 1e-10 * length          ? BoundaryId::contact :
                                      std::abs(z - length) < 1e-10 * length ? BoundaryId::fixed :
                                                                              BoundaryId::free);
              }
      }

      using BodyShape::attach_manifolds; // the 2D overload stays the base's
      void attach_manifolds(Triangulation<3> &tria) const override
      {
        tria.set_manifold(0, CylindricalManifold<3>(2));
      }

    private:
      double radius, length;
    };
  } // namespace

  void register_cylinder(BodyShapeRegistry &registry)
  {
    registry.add({"cylinder",
                  "a solid circular cylinder on the x3 axis, S_c its end x3 = 0, "
                  "fixed at the other end (3d)",
                  [](ParameterHandler &prm, const EntryLocator &locate) {
                    return std::make_unique<Cylinder>(prm, locate);
                  },
                  Cylinder::declare});
  }
} // namespace dualcontact
