#include <dualcontact/engine/engine.h>
#include <dualcontact/engine/halfspace/operator.h>
#include <dualcontact/output/surface_vtu.h>

#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** The elastic half-space on its square surface grid. */
    class HalfSpaceEngine : public ContactEngine
    {
    public:
      explicit HalfSpaceEngine(const EngineContext &context)
        : scene(context.scene)
        , stamp(context.stamp)
        , timer(context.timer)
        , grid(scene.body.half_space.grid_side, scene.body.half_space.grid_cells)
        , use_fft(scene.body.half_space.use_fft())
      {
        dealii::TimerOutput::Scope scope(context.timer, "half-space: influence operator");
        for (unsigned int k = 0; k < grid.n_cells(); ++k)
          points.push_back(grid.centre(k));
        op = std::make_unique<HalfSpaceOperator>(grid, scene.material.shear_modulus,
                                                 scene.material.poisson_ratio,
                                                 constraint_for(scene.loading.depth),
                                                 scene.contact.law->n_components(), use_fft,
                                                 scene.body.half_space.fft_planning);
      }

      std::string name() const override { return "half-space"; }
      std::string describe() const override
      {
        std::ostringstream s;
        s << "half-space, " << grid.cells_per_side() << " x " << grid.cells_per_side()
          << " cells, [B] " << (use_fft ? "by FFT" : "dense");
        return s.str();
      }
      SurfaceOperator &body() override { return *op; }

      ContactConstraint constraint_at(const double depth) override
      {
        ContactConstraint c = constraint_for(depth);
        op->set_directions(c.direction);
        return c;
      }

      double at_centre(const Vector<double> &field) const override
      {
        return grid.sample(field, 0., 0.);
      }

      Columns profile(const SurfaceState &state, const ContactConstraint &c) override
      {
        const auto           u = op->displacement(state.traction);
        const Vector<double> p = state.pressure();
        std::vector<double>  x, pressure, ux, uy, uz, gap;
        for (unsigned int i = 0; i < grid.cells_per_side(); ++i)
          {
            const double xi = grid.centre(grid.index(i, 0))[0];
            x.push_back(xi);
            pressure.push_back(0. - grid.sample(p, xi, 0.));
            ux.push_back(grid.sample(u[0], xi, 0.));
            uy.push_back(grid.sample(u[1], xi, 0.));
            uz.push_back(grid.sample(u[2], xi, 0.));
            gap.push_back(grid.sample(c.gap, xi, 0.));
          }
        Columns columns{{"x", x}, {"pressure", pressure}, {"u_x", ux}, {"u_y", uy}, {"u_z", uz}, {"gap", gap}};
        if (state.traction.n_components() == 3)
          for (unsigned int j = 1; j < 3; ++j)
            {
              const Vector<double> q = state.traction.component(j);
              std::vector<double>  column;
              for (const double xi : x)
                column.push_back(grid.sample(q, xi, 0.));
              columns.emplace_back("traction_t" + std::to_string(j), column);
            }
        return columns;
      }

      void write_fields(const std::string &dir, const SurfaceState &state,
                        const ContactConstraint &c) override
      {
        const auto     u         = op->displacement(state.traction);
        Vector<double> magnitude = state.pressure();
        for (auto &v : magnitude)
          v = 0. - v;
        const Vector<double> contact = state.sets.contact_indicator();
        std::vector<std::pair<std::string, const Vector<double> *>> fields{
          {"pressure", &magnitude}, {"u_x", &u[0]}, {"u_y", &u[1]},
          {"u_z", &u[2]},           {"gap", &c.gap}, {"contact", &contact}};
        // With friction: the tangential traction in the contact frame and
        // the status, 0 separated, 1 stick, 2 slip.
        std::vector<Vector<double>> friction;
        if (state.traction.n_components() == 3)
          {
            friction = {state.traction.component(1), state.traction.component(2),
                        Vector<double>(grid.n_cells())};
            for (unsigned int k = 0; k < grid.n_cells(); ++k)
              friction[2][k] = state.sets.stick.is_element(k) ? 1. : state.sets.slip.is_element(k) ? 2. : 0.;
            fields.insert(fields.end(), {{"traction_t1", &friction[0]},
                                         {"traction_t2", &friction[1]},
                                         {"status", &friction[2]}});
          }
        write_surface_vtu(dir + "/surface.vtu", grid, fields);
      }

      void add_to_summary(Summary &summary) const override
      {
        summary.add("grid_cells_per_side", long(grid.cells_per_side()));
        summary.add("grid_side", grid.side());
        summary.add("influence_application", std::string(use_fft ? "fft" : "dense"));
        summary.add("cg_iterations", long(op->cg_iterations));
        summary.add("operator_memory_mb", op->influence().memory_consumption() / 1048576.);
        summary.add("operator_setup_seconds", section_seconds(timer, "half-space: influence operator"));
      }

      std::string timing_line() const override
      {
        std::ostringstream s;
        s << op->n_applications << " operator applications of "
          << 1e3 * op->application_seconds / std::max(1u, op->n_applications) << " ms each";
        return s.str();
      }

    private:
      const SceneParameters             &scene;
      const Stamp                       &stamp;
      const dealii::TimerOutput         &timer;
      const SurfaceGrid                  grid;
      const bool                         use_fft;
      std::vector<Point<2>>              points;
      std::unique_ptr<HalfSpaceOperator> op;

      ContactConstraint constraint_for(const double depth) const
      {
        return make_contact_constraint(points, stamp, depth, scene.contact.condition);
      }
    };
  } // namespace

  std::unique_ptr<ContactEngine> make_halfspace_engine(const EngineContext &context)
  {
    return std::make_unique<HalfSpaceEngine>(context);
  }
} // namespace dualcontact
