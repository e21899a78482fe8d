#include <dualcontact/engine/engine.h>
#include <dualcontact/engine/halfspace/operator.h>
#include <dualcontact/iteration/scheme.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/friction_fields.h>
#include <dualcontact/output/surface_vti.h>

#include <dualcontact/base/memory.h>

#include <deal.II/base/mpi.h>

#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** "32768": megabytes as a whole number, however large. */
    std::string whole_megabytes(const double megabytes)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(0) << megabytes;
      return s.str();
    }

    /** The elastic half-space on its square surface grid. */
    class HalfSpaceEngine : public ContactEngine, public EngineOutput
    {
    public:
      EngineOutput &output() override { return *this; }

      explicit HalfSpaceEngine(const EngineContext &context)
        : scene(context.scene)
        , stamp(context.stamp)
        , timer(context.timer)
        , grid(scene.body.half_space.grid_side, scene.body.half_space.grid_cells)
        , use_fft(scene.body.half_space.use_fft())
      {
        dealii::TimerOutput::Scope scope(context.timer, "half-space: influence operator");
        // [B] needs its 3 x 3 blocks wherever the constraint or the law has
        // tangential parts (the operator decides the same way, from the
        // constraint; the normal-gap condition's is -e3 everywhere).
        const unsigned int law_components = scene.contact.law->n_components();
        const unsigned int blocks =
          scene.contact.condition == Condition::normal_gap && law_components == 1 ? 1 : 3;
        const double operator_mb =
          InfluenceOperator::estimated_bytes(grid.cells_per_side(), blocks, use_fft, periodic()) / 1048576.;
        const double megabytes = operator_mb + fields_megabytes(law_components);
        const bool root = dealii::Utilities::MPI::this_mpi_process(context.communicator) == 0;
        const std::string needs = std::to_string(grid.cells_per_side()) + " needs about " +
                                  whole_megabytes(megabytes) + " MB per rank (the influence operator" +
                                  (use_fft ? " " : " applied dense ") + whole_megabytes(operator_mb) +
                                  " MB, the iteration's fields the rest)";
        // Refused before anything of the grid's size is made, alike on every
        // rank: an allocation that fails halfway, or succeeds into swap, is
        // no answer.
        const double available = megabytes_available_per_rank(context.communicator);
        if (megabytes > available)
          throw entry_error(context.locate, "Body/Half-space/Grid cells per side",
                            needs + ", more than the " + whole_megabytes(available) +
                              " MB this run may still take; use a smaller grid" +
                              (use_fft ? "" : " or Influence matrix application = fft"));
        if (root && megabytes > 256)
          std::cout << "  half-space: " << grid.cells_per_side() << " x " << grid.cells_per_side()
                    << " cells, about " << whole_megabytes(megabytes) << " MB per rank (the operator "
                    << whole_megabytes(operator_mb) << " MB)" << std::endl;
        const ContactConstraint first = constraint_for(scene.loading.depth);
        try
          {
            op = std::make_unique<HalfSpaceOperator>(grid, scene.material.surface_pair(), first,
                                                     scene.contact.law->n_components(), use_fft,
                                                     scene.body.half_space.fft_planning,
                                                     scene.body.half_space.fft_threads, periodic());
          }
        catch (const std::bad_alloc &)
          {
            throw entry_error(context.locate, "Body/Half-space/Grid cells per side",
                              needs + ", and that much memory could not be had; use a smaller grid");
          }
      }

      std::string name() const override { return "half-space"; }
      std::string describe() const override
      {
        std::ostringstream s;
        s << (periodic() ? "periodic half-space, " : "half-space, ") << grid.cells_per_side() << " x "
          << grid.cells_per_side() << " cells, [B] " << (use_fft ? "by FFT" : "dense");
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
        return line_profile(state, c, false);
      }

      Columns cross_profile(const SurfaceState &state, const ContactConstraint &c) override
      {
        return line_profile(state, c, true);
      }

      RollingPath rolling_path() const override
      {
        RollingPath path{grid.cell_size(), cell_centres(), {}};
        const unsigned int m = grid.cells_per_side();
        for (unsigned int j = 0; j < m; ++j)
          for (unsigned int i = 0; i < m; ++i)
            path.upstream.push_back(grid.index(i > 0 ? i - 1 : 0, j));
        return path;
      }

      std::string write_fields(const std::string &dir, const SurfaceState &state,
                               const ContactConstraint &c, const std::string &label) override
      {
        const auto     u         = op->displacement(state.traction);
        Vector<double> magnitude = op->pressure_field(state.normal_traction());
        const Vector<double> contact = state.sets.contact_indicator();
        const Vector<double> deformed = deformed_gap(state, c);
        SurfaceScalarFields fields{{"pressure", &magnitude}};
        SurfaceVectorFields vectors;
        // The displacement as a vector where every component is computed
        // (the whole influence matrix), else its normal component alone.
        if (u[0].size() > 0 && u[1].size() > 0 && u[2].size() > 0)
          vectors.push_back({"displacement", {{&u[0], &u[1], &u[2]}}});
        else if (u[2].size() > 0)
          fields.emplace_back("u_z", &u[2]);
        fields.insert(fields.end(), {{"initial_gap", &c.gap},
                                     {"deformed_gap", &deformed},
                                     {"contact", &contact}});
        // With friction and rolling: the same names on both engines.
        const FrictionFields friction(state);
        friction.append_to(fields);
        // The traction the stamp exerts, as a vector (its normal part alone without friction).
        std::array<Vector<double>, 3> slip;
        const auto traction = FrictionFields::in_global_frame(state.traction, c.direction, 0);
        vectors.push_back({"traction", {{&traction[0], &traction[1], &traction[2]}}});
        if (state.rolling_slip.n_points() == state.traction.n_points() && state.rolling_slip.n_components() == 3)
          {
            slip = FrictionFields::in_global_frame(state.rolling_slip, c.direction, 1);
            vectors.push_back({"slip", {{&slip[0], &slip[1], &slip[2]}}});
          }
        const std::string name = (label.empty() ? "surface" : "surface_" + label) + ".vti";
        write_surface_vti(dir + "/" + name, grid, fields, vectors);
        return name;
      }

      std::pair<std::string, std::string> edge_warning(const ContactSets &sets) const override
      {
        if (periodic()) // a period has no edge: the contact goes on across it
          return {};
        const unsigned int m = grid.cells_per_side();
        unsigned int       on_edge = 0;
        for (unsigned int i = 0; i < m; ++i)
          for (const unsigned int k :
               {grid.index(i, 0), grid.index(i, m - 1), grid.index(0, i), grid.index(m - 1, i)})
            on_edge += sets.in_contact(k);
        if (on_edge == 0)
          return {};
        std::ostringstream s;
        s << "the contact reaches the edge of the half-space grid (" << on_edge
          << " border cells in contact, corners counted twice): the pressure beyond it is "
             "missing and the answer is cut; enlarge Body/Half-space/Grid side length";
        return {"contact_at_grid_edge", s.str()};
      }

      void add_to_summary(Summary &summary) const override
      {
        summary.add("grid_cells_per_side", long(grid.cells_per_side()));
        summary.add("grid_side", grid.side());
        summary.add("half_space_boundary", std::string(periodic() ? "periodic" : "free"));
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
      std::unique_ptr<HalfSpaceOperator> op;

      bool periodic() const { return scene.body.half_space.periodic; }

      /**
       * The fields sampled along the diameter x2 = 0 (or, @p across, along
       * x1 = 0), the coordinate increasing; the friction and rolling
       * columns where the state has them.
       */
      Columns line_profile(const SurfaceState &state, const ContactConstraint &c, const bool across)
      {
        std::vector<double> s;
        for (unsigned int i = 0; i < grid.cells_per_side(); ++i)
          s.push_back(grid.centre(grid.index(i, 0))[0]);
        Columns columns{{across ? "y" : "x", s}};
        // Each field sampled as soon as it is had: no copy of the grid's
        // fields is held beside the solver's.
        const auto add = [&](const std::string &name, const Vector<double> &values) {
          std::vector<double> column;
          for (const double si : s)
            column.push_back(across ? grid.sample(values, 0., si) : grid.sample(values, si, 0.));
          columns.emplace_back(name, column);
        };
        add("pressure", op->pressure_field(state.normal_traction()));
        {
          const auto u = op->displacement(state.traction);
          // u_x, u_y only where computed (not with the normal block alone).
          for (unsigned int axis = 0; axis < 3; ++axis)
            if (u[axis].size() > 0)
              add(std::string("u_") + "xyz"[axis], u[axis]);
        }
        add("initial_gap", c.gap);
        add("deformed_gap", deformed_gap(state, c));
        for (unsigned int j = 1; j < state.traction.n_components(); ++j)
          add("traction_t" + std::to_string(j), state.traction.component(j));
        for (unsigned int j = 1; j < state.rolling_slip.n_components(); ++j)
          add("slip_t" + std::to_string(j), state.rolling_slip.component(j));
        return columns;
      }

      /** g - c . u: what is left of the gap once the body has deformed (0 in contact). */
      static Vector<double> deformed_gap(const SurfaceState &state, const ContactConstraint &c)
      {
        Vector<double> g = c.gap;
        if (state.displacement.n_points() == g.size())
          for (unsigned int k = 0; k < g.size(); ++k)
            g[k] -= state.displacement(k, 0);
        return g;
      }

      ContactConstraint constraint_for(const double depth) const
      {
        return make_contact_constraint(cell_centres(), stamp, depth, scene.contact.condition);
      }

      /**
       * What the run holds of the grid's size beside [B]: the iterate, the
       * residual, the displacement, the gap and the scheme's vectors, as
       * many values per cell and component as the scheme says it holds.
       */
      double fields_megabytes(const unsigned int components) const
      {
        const double values = scheme_registry().traits(scene.solver.scheme).values_per_point;
        return values * sizeof(double) * components * double(grid.n_cells()) / 1048576.;
      }

      /** The contact points, made when asked: not held through the solve. */
      std::vector<Point<2>> cell_centres() const
      {
        std::vector<Point<2>> centres(grid.n_cells());
        for (unsigned int k = 0; k < grid.n_cells(); ++k)
          centres[k] = grid.centre(k);
        return centres;
      }
    };
  } // namespace

  std::vector<SummaryKey> halfspace_summary_keys()
  {
    return {
      {"grid_cells_per_side", "mesh", "count", "M, the half-space grid's cells per side"},
      {"grid_side", "mesh", "[L]", "the half-space grid's side length"},
      {"half_space_boundary", "mesh", "text", "free (an unbounded half-space) or periodic (the grid one period)"},
      {"influence_application", "mesh", "text", "how [B] is applied: fft or dense"},
      {"cg_iterations", "solver", "count", "conjugate-gradient iterations of the half-space dual (inverse of [B])"},
      {"operator_setup_seconds", "timings", "[s]", "half-space: building [B]"},
      {"operator_memory_mb", "timings", "[MB]", "half-space: [B]'s memory"},
    };
  }

  std::unique_ptr<ContactEngine> make_halfspace_engine(const EngineContext &context)
  {
    return std::make_unique<HalfSpaceEngine>(context);
  }
} // namespace dualcontact
