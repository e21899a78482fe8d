#include <dualcontact/engine/engine.h>
#include <dualcontact/engine/fem/surface_operator.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/friction_fields.h>

#include <algorithm>
#include <limits>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** A finite body meshed with finite elements. */
    template <int dim>
    class FemEngine : public ContactEngine, public EngineOutput
    {
    public:
      EngineOutput &output() override { return *this; }

      explicit FemEngine(const EngineContext &context)
        : scene(context.scene)
        , stamp(context.stamp)
        , timer(context.timer)
        , locate(context.locate)
        , fem(make_body(context))
      {
        // The greatest possible contact zone: the part of S_c the stamp can
        // reach within the gap bound. Only it takes part in the iteration.
        const auto &fe   = scene.body.fe;
        const auto  keep = constraint_for(scene.loading.depth).within(fe.contact_zone_gap);
        if (keep.empty())
          {
            std::ostringstream why;
            why << "the stamp cannot touch the contact surface: no point of S_c is within "
                << fe.contact_zone_gap << " of it at depth " << scene.loading.depth
                << " (Loading/Depth); a deeper stamp or a larger gap reaches it";
            throw entry_error(context.locate, "Body/Finite element/Contact zone gap", why.str());
          }
        std::vector<bool> beyond_stamp;
        for (const auto &p : fem->surface().points())
          beyond_stamp.push_back(!stamp.reaches(Point<2>(p[0], p[1])));
        fem->restrict_contact_points(keep, beyond_stamp);
        // Refuse a contact zone rolling cannot difference now, not after the normal solve.
        if (scene.loading.rolling.rolls())
          rolling_path();
        symmetry = fe.symmetry == Symmetry::quarter ? 4. : fe.symmetry == Symmetry::half ? 2. : 1.;
        if (dim == 2 && symmetry > 1)
          symmetry = 2.;
      }

      std::string name() const override { return "fem"; }
      std::string describe() const override
      {
        std::ostringstream s;
        s << scene.body.model << " (" << dim << "d), " << fem->element_name() << ", "
          << fem->n_dofs() << " dofs, " << fem->n_points() << " contact nodes";
        return s.str();
      }
      SurfaceOperator &body() override { return *fem; }

      ContactConstraint constraint_at(const double depth) override
      {
        ContactConstraint c = constraint_for(depth);
        check_directions(c.direction);
        fem->set_directions(c.direction);
        return c;
      }

      double symmetry_factor() const override { return symmetry; }
      bool   plane_strain() const override { return dim == 2; }
      double contact_surface_radius() const override
      {
        return scene.body.fe.shape->contact_surface_radius();
      }

      double at_centre(const Vector<double> &field) const override
      {
        const auto &p    = fem->surface().points();
        unsigned    best = 0;
        for (unsigned k = 1; k < p.size(); ++k)
          if (lateral_distance(p[k]) < lateral_distance(p[best]))
            best = k;
        return field[best];
      }

      Columns profile(const SurfaceState &state, const ContactConstraint &c) override
      {
        // The nodes of S_c on the line x2 = 0, or on any mesh (an unstructured
        // one has few nodes exactly on it) within half their own spacing.
        const auto               &p    = fem->surface().points();
        const auto               &area = fem->point_areas();
        std::vector<unsigned int> line;
        for (unsigned k = 0; k < p.size(); ++k)
          if (dim == 2 || std::abs(p[k][1]) < 1e-8 * (1 + std::abs(p[k][0])) ||
              std::abs(p[k][1]) < 0.5 * std::sqrt(area[k]))
            line.push_back(k);
        std::sort(line.begin(), line.end(), [&](unsigned a, unsigned b) { return p[a][0] < p[b][0]; });
        std::vector<double>  x, x3, pressure, w, gap, deformed;
        const Vector<double> field = fem->pressure_field(state.normal_traction());
        for (const unsigned k : line)
          {
            x.push_back(p[k][0]);
            x3.push_back(p[k][2]);
            pressure.push_back(field[k]);
            w.push_back(state.displacement(k, 0));
            gap.push_back(c.gap[k]);
            deformed.push_back(c.gap[k] - state.displacement(k, 0));
          }
        Columns columns{{"x", x},   {"x3", x3},          {"pressure", pressure},
                        {"w", w},   {"initial_gap", gap}, {"deformed_gap", deformed}};
        // With friction, as on the half-space: the tangential traction and
        // displacement in the contact frame.
        for (unsigned int j = 1; j < state.traction.n_components(); ++j)
          for (const bool traction : {true, false})
            {
              std::vector<double> column;
              for (const unsigned k : line)
                column.push_back(traction ? state.traction(k, j) : state.displacement(k, j));
              columns.emplace_back((traction ? "traction_t" : "u_t") + std::to_string(j), column);
            }
        return columns;
      }

      /**
       * Rolling differences u(x) - u(x - h e1) need each node's upstream
       * neighbour exactly one step h away on its line x2 = const: h is the
       * smallest node spacing along x1, and every node that has a node
       * upstream on its line must have one at h (a uniformly refined
       * contact zone); a node with none is at the inflow edge, its own
       * upstream, as on the half-space grid.
       */
      RollingPath rolling_path() const override
      {
        const auto &p = fem->surface().points();
        RollingPath path;
        for (const auto &x : p)
          path.position.emplace_back(x[0], x[1]);
        const unsigned int n = p.size();
        // The nearest node upstream on each node's line (n^2: S_c has
        // hundreds to thousands of nodes).
        std::vector<unsigned int> nearest(n, dealii::numbers::invalid_unsigned_int);
        double                    extent = 0;
        for (unsigned int k = 0; k < n; ++k)
          extent = std::max(extent, std::abs(p[k][0]) + std::abs(p[k][1]));
        const double same = 1e-9 * (1 + extent);
        double       h    = std::numeric_limits<double>::max();
        for (unsigned int k = 0; k < n; ++k)
          {
            for (unsigned int l = 0; l < n; ++l)
              if (std::abs(p[l][1] - p[k][1]) < same && p[l][0] < p[k][0] - same &&
                  (nearest[k] == dealii::numbers::invalid_unsigned_int || p[l][0] > p[nearest[k]][0]))
                nearest[k] = l;
            if (nearest[k] != dealii::numbers::invalid_unsigned_int)
              h = std::min(h, p[k][0] - p[nearest[k]][0]);
          }
        path.step = h;
        for (unsigned int k = 0; k < n; ++k)
          {
            if (nearest[k] == dealii::numbers::invalid_unsigned_int)
              {
                path.upstream.push_back(k);
                continue;
              }
            const double d = p[k][0] - p[nearest[k]][0];
            if (d > h * (1 + 1e-6))
              {
                std::ostringstream m;
                m.precision(4);
                m << "rolling on a finite body needs the contact nodes evenly spaced along x1 (the "
                     "rolling step h = "
                  << h << "): at (" << p[k][0] << ", " << p[k][1] << ") the next node upstream is " << d
                  << " away; refine the whole contact zone alike (a Refinement radius that covers "
                     "Contact zone gap's zone, or global refinement only)";
                throw entry_error(locate, "Body/Finite element/Refinement radius", m.str());
              }
            path.upstream.push_back(nearest[k]);
          }
        return path;
      }

      std::string write_fields(const std::string &dir, const SurfaceState &state,
                               const ContactConstraint &c, const std::string &label) override
      {
        const std::string stem = label.empty() ? "volume_00" : "volume_" + label;
        Vector<double>    magnitude = fem->pressure_field(state.normal_traction());
        const Vector<double> contact = state.sets.contact_indicator();
        ContactPointFields   fields{{"pressure", &magnitude}, {"initial_gap", &c.gap}, {"contact", &contact}};
        // With friction and rolling: the same names on both engines.
        const FrictionFields friction(state);
        friction.append_to(fields);
        // As vectors in x1, x2, x3: the traction the stamp exerts (its
        // normal part too), and the slip when rolling.
        const auto          traction = FrictionFields::in_global_frame(state.traction, c.direction, 0);
        ContactPointVectors vectors{{"traction", {{&traction[0], &traction[1], &traction[2]}}}};
        std::array<Vector<double>, 3> slip;
        if (state.rolling_slip.n_points() == state.traction.n_points() && state.rolling_slip.n_components() == 3)
          {
            slip = FrictionFields::in_global_frame(state.rolling_slip, c.direction, 1);
            vectors.push_back({"slip", {{&slip[0], &slip[1], &slip[2]}}});
          }
        fem->write_fields(dir, stem, fields, vectors);
        return stem + ".pvtu";
      }
      bool fields_on_every_rank() const override { return true; }

      std::pair<std::string, std::string> edge_warning(const ContactSets &sets) const override
      {
        const ContactSurface<dim> &surface = fem->surface();
        unsigned int               on_rim = 0, rim = 0;
        for (unsigned int k = 0; k < surface.size(); ++k)
          if (surface.on_rim(k))
            {
              ++rim;
              on_rim += sets.in_contact(k);
            }
        if (on_rim == 0)
          return {};
        std::ostringstream s;
        s << "the contact reaches the edge of the candidate contact surface S_c (" << on_rim << " of its "
          << rim << " rim nodes in contact): beyond it no contact is possible, so the answer may be "
             "cut; enlarge Body/Finite element/Contact zone gap, or the body's contact face";
        return {"contact_at_surface_edge", s.str()};
      }

      void add_to_summary(Summary &summary) const override
      {
        const SolveStatistics &s = fem->statistics();
        summary.add("dimension", long(dim));
        summary.add("degree", long(scene.body.fe.degree));
        summary.add("elements", fem->element_name());
        summary.add("dofs", long(fem->n_dofs()));
        summary.add("contact_nodes", long(fem->n_points()));
        summary.add("linear_solver", linear_solver_choices.name(scene.body.fe.linear_solver));
        summary.add("setup_seconds", section_seconds(timer, "fem: setup"));
        summary.add("assembly_seconds", section_seconds(timer, "fem: matrices and preconditioners"));
        summary.add("solve_seconds", section_seconds(timer, "fem: elastic solves"));
        summary.add("first_solve_seconds", s.first_solve_seconds);
        summary.add("elastic_solves", long(s.n_solves));
        summary.add("green_self_factor", fem->green_self_factor());
        summary.add("linear_iterations", long(s.linear_iterations));
        summary.add("first_solve_iterations", long(s.first_solve_iterations));
        summary.add("symmetry_factor", symmetry);
      }

      std::string timing_line() const override
      {
        const SolveStatistics &s = fem->statistics();
        std::ostringstream     o;
        o << "setup " << section_seconds(timer, "fem: setup") << " s, matrices and AMG "
          << section_seconds(timer, "fem: matrices and preconditioners") << " s, " << s.n_solves
          << " elastic solves " << section_seconds(timer, "fem: elastic solves") << " s ("
          << s.linear_iterations << " CG iterations, " << s.first_solve_iterations
          << " in the first)";
        return o.str();
      }

    private:
      const SceneParameters                    &scene;
      const Stamp                              &stamp;
      dealii::TimerOutput                      &timer;
      const EntryLocator                        locate;
      std::unique_ptr<FemSurfaceOperator<dim>> fem;
      double                                    symmetry = 1;

      static std::unique_ptr<FemSurfaceOperator<dim>> make_body(const EngineContext &context)
      {
        dealii::TimerOutput::Scope scope(context.timer, "fem: setup");
        const auto &body = context.scene.body;
        return std::make_unique<FemSurfaceOperator<dim>>(
          body.fe, mesh_context(context.scene, context.scene_file, context.locate),
          context.communicator, context.scene.material.shear_modulus,
          context.scene.material.poisson_ratio, context.timer);
      }

      static double lateral_distance(const Point<3> &x) { return std::hypot(x[0], x[1]); }

      /** Every rank has every node: the same refusal everywhere. */
      void check_directions(const std::vector<Tensor<1, 3>> &directions) const
      {
        const auto &s = fem->surface();
        for (unsigned k = 0; k < directions.size(); ++k)
          if (!solvable_direction<dim>(s.normals()[k], directions[k]))
            {
              std::ostringstream m;
              m.precision(3);
              m << "at the contact node (" << s.points()[k][0] << ", " << s.points()[k][1] << ", "
                << s.points()[k][2] << ") the contact direction (" << directions[k]
                << ") is too oblique to the body's surface there (normal " << s.normals()[k]
                << ") to be prescribed: a smaller gap leaves such nodes out of S_c, or use "
                   "Contact/Non-penetration condition = normal gap";
              throw entry_error(locate, "Body/Finite element/Contact zone gap", m.str());
            }
      }

      ContactConstraint constraint_for(const double depth) const
      {
        const auto &s = fem->surface();
        return make_contact_constraint(s.points(), s.normals(), stamp, depth, scene.contact.condition);
      }
    };
  } // namespace

  std::vector<SummaryKey> fem_summary_keys()
  {
    return {
      {"dimension", "mesh", "count", "2 (plane strain) or 3 (FEM)"},
      {"degree", "mesh", "count", "the finite elements' polynomial degree"},
      {"elements", "mesh", "text", "the element family, as \"Q1 hexahedra\" or \"P2 tetrahedra\""},
      {"dofs", "mesh", "count", "displacement unknowns"},
      {"contact_nodes", "mesh", "count", "nodes of the candidate contact surface S_c"},
      {"symmetry_factor", "mesh", "[-]", "the share of the body modelled is 1/symmetry_factor; forces and areas are for the whole body"},
      {"linear_solver", "solver", "text", "the FEM linear solver"},
      {"elastic_solves", "solver", "count", "FEM elastic solves, the step estimate's included"},
      {"green_self_factor", "solver", "[-]", "FEM dual preconditioned with the half-space compliance: its self terms' factor, fitted to the body (doc/theory.md section 7; 0 when unused)"},
      {"linear_iterations", "solver", "count", "linear solver iterations over all elastic solves"},
      {"first_solve_iterations", "solver", "count", "FEM: CG iterations of the first (cold) elastic solve (0 with the direct solver); linear_iterations over it is the contact solve's cost in cold solves"},
      {"setup_seconds", "timings", "[s]", "FEM: mesh, dofs and constraints"},
      {"assembly_seconds", "timings", "[s]", "FEM: matrices and preconditioners"},
      {"solve_seconds", "timings", "[s]", "FEM: all elastic solves"},
      {"first_solve_seconds", "timings", "[s]", "FEM: the first (cold) elastic solve"},
    };
  }

  std::unique_ptr<ContactEngine> make_fem_engine(const EngineContext &context)
  {
    if (context.scene.body.fe.dimension == 2)
      return std::make_unique<FemEngine<2>>(context);
    return std::make_unique<FemEngine<3>>(context);
  }
} // namespace dualcontact
