#include <dualcontact/engine/fem/body_shape.h>

#include <deal.II/grid/grid_generator.h>

#include <algorithm>
#include <cmath>


namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /**
     * |x1|, |x2| <= W/2 (from 0 on symmetry planes), 0 <= x3 <= H: S_c the
     * face x3 = 0, fixed at x3 = H, the sides free or held in the contact
     * plane. A thin block is a layer bonded to a rigid foundation.
     */
    class Block : public BodyShape
    {
    public:
      Block(ParameterHandler &prm, const EntryLocator &locate)
      {
        prm.enter_subsection("Block");
        W = prm.get_double("Width");
        H = prm.get_double("Height");
        sides_in_plane = prm.get("Sides") == "held in plane";
        prm.leave_subsection();
        require(W > 0, locate, "Body/Finite element/Block/Width", "must be > 0");
        require(H > 0, locate, "Body/Finite element/Block/Height", "must be > 0");
        // The coarse cells are about H wide, at most 64 to a side (flatter
        // beyond): a layer thinner than W / 1024 would need cells flatter
        // than 16 : 1 or millions of them before any refinement.
        require(W / H <= 1024, locate, "Body/Finite element/Block/Height",
                "the block is " + std::to_string(long(W / H)) +
                  " times wider than thick; at most 1024 (a layer that thin on a "
                  "rigid foundation is best given a smaller Width around the contact)");
      }

      static void declare(ParameterHandler &prm)
      {
        prm.enter_subsection("Block");
        prm.declare_entry("Width", "4", Patterns::Double(0), "[L] Side along x1 and x2.");
        prm.declare_entry("Height", "2", Patterns::Double(0), "[L] Thickness along x3.");
        prm.declare_entry("Sides", "free", Patterns::Selection("free|held in plane"),
                          "The four sides |x1| = W/2, |x2| = W/2: traction-free, or held in "
                          "the contact plane (u1 = u2 = 0, u3 free: rollers that let the "
                          "block slide along x3, as deal.II's step-42 holds its cube). "
                          "Symmetry planes stay symmetry planes.");
        prm.leave_subsection();
      }

      void make_coarse_mesh(Triangulation<2> &t, const MeshContext &c) const override { make(t, c); }
      void make_coarse_mesh(Triangulation<3> &t, const MeshContext &c) const override { make(t, c); }
      bool supports_symmetry_planes() const override { return true; }

    private:
      double W, H;
      bool   sides_in_plane;

      template <int dim>
      void make(Triangulation<dim> &tria, const MeshContext &context) const
      {
        Point<dim>                lower, upper;
        std::vector<unsigned int> cells(dim);
        for (unsigned d = 0; d + 1 < dim; ++d)
          {
            const bool cut = (context.symmetry == Symmetry::half && d == 0) ||
                             context.symmetry == Symmetry::quarter;
            lower[d] = cut ? 0. : -W / 2;
            upper[d] = W / 2;
            cells[d] = unsigned(std::clamp(std::round((upper[d] - lower[d]) / H), 1., 64.));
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
                unsigned int       id = sides_in_plane ? BoundaryId::side_in_plane : BoundaryId::free;
                if (direction == dim - 1)
                  id = lower_side ? BoundaryId::contact : BoundaryId::fixed;
                else if (lower_side && lower[direction] == 0.)
                  id = direction == 0 ? BoundaryId::symmetry_x : BoundaryId::symmetry_y;
                face->set_boundary_id(id);
              }
      }
    };
  } // namespace

  void register_block(BodyShapeRegistry &registry)
  {
    registry.add({"block",
                  "|x1|, |x2| <= width/2, 0 <= x3 <= height, S_c the face x3 = 0, "
                  "fixed at x3 = height (a thin block is a layer on a rigid foundation)",
                  [](ParameterHandler &prm, const EntryLocator &locate) {
                    return std::make_unique<Block>(prm, locate);
                  },
                  Block::declare});
  }
} // namespace dualcontact
