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
    /** A half ball with its pole at the origin, its curved side S_c towards x3 < 0. */
    class Hemisphere : public BodyShape
    {
    public:
      Hemisphere(ParameterHandler &prm, const EntryLocator &)
      {
        prm.enter_subsection("Hemisphere");
        R = prm.get_double("Radius");
        prm.leave_subsection();
      }

      static void declare(ParameterHandler &prm)
      {
        prm.enter_subsection("Hemisphere");
        prm.declare_entry("Radius", "1", Patterns::Double(0), "[L] Radius of the half ball.");
        prm.leave_subsection();
      }

      void make_coarse_mesh(Triangulation<2> &t, const MeshContext &) const override { make(t); }
      void make_coarse_mesh(Triangulation<3> &t, const MeshContext &) const override { make(t); }
      void attach_manifolds(Triangulation<2> &t) const override { attach(t); }
      void attach_manifolds(Triangulation<3> &t) const override { attach(t); }
      // The curved surface needs a curved mapping to keep its area and normals.
      unsigned int mapping_degree(const unsigned int degree) const override { return degree + 1; }
      double       contact_surface_radius() const override { return R; }

    private:
      double R;

      template <int dim>
      void make(Triangulation<dim> &tria) const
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
        tria.set_all_manifold_ids_on_boundary(0);
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                const bool flat = std::abs(face->center()[dim - 1] - R) < 1e-10 * R;
                face->set_boundary_id(flat ? BoundaryId::fixed : BoundaryId::contact);
                // The flat face alone, not its edges: the rim is a great
                // circle of the sphere and must stay on it, or the flat face
                // refines into a polygon inside the circle.
                if (flat)
                  face->set_manifold_id(numbers::flat_manifold_id);
              }
        attach(tria);
      }

      template <int dim>
      void attach(Triangulation<dim> &tria) const
      {
        Point<dim> centre;
        centre[dim - 1] = R;
        tria.set_manifold(0, SphericalManifold<dim>(centre));
      }
    };
  } // namespace

  void register_hemisphere(BodyShapeRegistry &registry)
  {
    registry.add({"hemisphere",
                  "a solid half ball of radius R with its pole at the origin and "
                  "its curved side, S_c, towards the stamp, fixed on its flat face",
                  [](ParameterHandler &prm, const EntryLocator &locate) {
                    return std::make_unique<Hemisphere>(prm, locate);
                  },
                  Hemisphere::declare});
  }
} // namespace dualcontact
