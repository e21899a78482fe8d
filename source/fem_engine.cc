#include <dualcontact/contact_engine.h>
#include <dualcontact/fem_body.h>
#include <dualcontact/input_error.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <numeric>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** A finite body meshed with finite elements. */
    template <int dim>
    class FemEngine : public ContactEngine
    {
    public:
      FemEngine(const SceneParameters &scene, const std::string &scene_file, const Stamp &stamp,
                MPI_Comm comm, const EntryLocator &locate)
        : scene(scene)
        , stamp(stamp)
        , fem(scene, scene_file, comm, locate)
      {
        // The greatest possible contact zone: the part of S_c the stamp can
        // reach within the gap bound. Only it takes part in the iteration.
        const ContactConstraint c = constraint_for(scene.loading.depth);
        const auto keep = c.within(scene.body.fe.contact_zone_gap);
        if (keep.empty())
          throw InputError(locate("Body/Finite element/Contact zone gap") +
                           ": entry 'Body/Finite element/Contact zone gap': the stamp "
                           "cannot touch the contact surface: no point of S_c is within " +
                           std::to_string(scene.body.fe.contact_zone_gap) + " of it");
        fem.restrict_contact_points(keep);
        symmetry = scene.body.fe.symmetry == "quarter" ? 4. :
                   scene.body.fe.symmetry == "half"    ? 2. : 1.;
        if (dim == 2 && symmetry > 1)
          symmetry = 2.;
      }

      std::string name() const override { return "fem"; }
      std::string describe() const override
      {
        std::ostringstream s;
        s << scene.body.model << " (" << dim << "d), Q" << scene.body.fe.degree << ", "
          << fem.n_dofs() << " dofs, " << fem.n_points() << " contact nodes";
        return s.str();
      }
      SurfaceOperator &body() override { return fem; }

      ContactConstraint constraint_at(const double depth) override
      {
        ContactConstraint c = constraint_for(depth);
        fem.set_directions(c.direction);
        return c;
      }

      double symmetry_factor() const override { return symmetry; }

      double at_centre(const Vector<double> &field) const override
      {
        const auto &p    = fem.contact_points();
        unsigned    best = 0;
        for (unsigned k = 1; k < p.size(); ++k)
          if (lateral_distance(p[k]) < lateral_distance(p[best]))
            best = k;
        return field[best];
      }

      Columns profile(const SurfaceState &state, const ContactConstraint &c) override
      {
        const auto               &p = fem.contact_points();
        std::vector<unsigned int> line;
        for (unsigned k = 0; k < p.size(); ++k)
          if (dim == 2 || std::abs(p[k][1]) < 1e-8 * (1 + std::abs(p[k][0])))
            line.push_back(k);
        std::sort(line.begin(), line.end(), [&](unsigned a, unsigned b) { return p[a][0] < p[b][0]; });
        std::vector<double> x, x3, pressure, w, gap;
        for (const unsigned k : line)
          {
            x.push_back(p[k][0]);
            x3.push_back(p[k][2]);
            pressure.push_back(0. - state.pressure[k]);
            w.push_back(state.displacement[k]);
            gap.push_back(c.gap[k]);
          }
        return Columns{{"x", x}, {"x3", x3}, {"pressure", pressure}, {"w", w}, {"gap", gap}};
      }

      void write_fields(const std::string &dir, const SurfaceState &state,
                        const ContactConstraint &c) override
      {
        fem.write_fields(dir, state.pressure, c.gap, state.contact);
      }

      void add_to_summary(Summary &summary) const override
      {
        const FemStatistics &s = fem.statistics();
        summary.add("dimension", long(dim));
        summary.add("degree", long(scene.body.fe.degree));
        summary.add("dofs", long(fem.n_dofs()));
        summary.add("contact_nodes", long(fem.n_points()));
        summary.add("linear_solver", scene.body.fe.linear_solver);
        summary.add("setup_seconds", s.setup_seconds);
        summary.add("assembly_seconds", s.assembly_seconds);
        summary.add("solve_seconds", s.solve_seconds);
        summary.add("first_solve_seconds", s.first_solve_seconds);
        summary.add("elastic_solves", long(s.n_solves));
        summary.add("linear_iterations", long(s.linear_iterations));
        summary.add("symmetry_factor", symmetry);
      }

      std::string timing_line() const override
      {
        const FemStatistics &s = fem.statistics();
        std::ostringstream   o;
        o << "setup " << s.setup_seconds << " s, matrices and AMG " << s.assembly_seconds
          << " s, " << s.n_solves << " elastic solves " << s.solve_seconds << " s ("
          << s.linear_iterations << " CG iterations)";
        return o.str();
      }

    private:
      const SceneParameters &scene;
      const Stamp           &stamp;
      FemBody<dim>           fem;
      double                 symmetry = 1;

      static double lateral_distance(const Point<3> &x) { return std::hypot(x[0], x[1]); }

      ContactConstraint constraint_for(const double depth) const
      {
        return make_contact_constraint(fem.contact_points(), fem.contact_normals(), stamp, depth,
                                       scene.contact.condition);
      }
    };
  } // namespace

  std::unique_ptr<ContactEngine> make_fem_engine(const SceneParameters &scene,
                                                 const std::string &scene_file,
                                                 const Stamp &stamp, MPI_Comm comm,
                                                 const EntryLocator &locate)
  {
    if (scene.body.fe.dimension == 2)
      return std::make_unique<FemEngine<2>>(scene, scene_file, stamp, comm, locate);
    return std::make_unique<FemEngine<3>>(scene, scene_file, stamp, comm, locate);
  }
} // namespace dualcontact
