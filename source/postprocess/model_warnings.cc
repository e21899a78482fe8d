#include <dualcontact/postprocess/postprocessor.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /**
     * What makes a converged answer untrustworthy although nothing failed:
     * contact cut by the edge of the modelled surface, low-order elements
     * near incompressibility (volumetric locking), and what the solve itself
     * noted. Each goes to the summary's warnings and to the screen.
     */
    class ModelWarnings : public Postprocessor
    {
      /**
       * Contact the surface's points cannot resolve: the stamp presses in
       * (its lowest point is on the axis, so any depth > 0 penetrates the
       * undeformed surface there) but no point is in contact, or so few that
       * the contact radius is under two cells (fewer than 4 pi points of the
       * whole body; 4 across in plane strain).
       */
      static std::pair<std::string, std::string> resolution_warning(const RunContext &context)
      {
        const double in_contact = context.state.sets.n_in_contact() * context.engine.symmetry_factor();
        const double fewest     = context.engine.plane_strain() ? 4. : 4 * M_PI;
        std::ostringstream s;
        double closest = std::numeric_limits<double>::infinity();
        for (unsigned int k = 0; k < context.constraint.gap.size(); ++k)
          closest = std::min(closest, context.constraint.gap[k]);
        // Out of reach: no point within the stamp's reach, and the stamp's
        // lowest point (at the origin) short of the surface too; a ball
        // pressing in between the points is below the resolution instead.
        const bool short_at_origin = context.stamp.height(Point<2>(0, 0)) >= context.outcome.depth;
        if (in_contact == 0 && closest > 0 && short_at_origin)
          {
            s << "at depth " << context.outcome.depth
              << " no surface point is within the stamp's reach (the smallest gap is " << closest
              << "): no contact, zero force; a deeper Loading/Depth reaches the surface";
            return {"stamp_out_of_reach", s.str()};
          }
        if (in_contact == 0 && context.outcome.depth > 0)
          {
            s << "the stamp presses " << context.outcome.depth
              << " into the surface, but no surface point is in contact: the contact is smaller "
                 "than the cells, and the zero force is the grid's, not the body's; refine near "
                 "the contact (Grid cells per side, or the mesh)";
            return {"contact_below_resolution", s.str()};
          }
        if (in_contact > 0 && in_contact < fewest)
          {
            s << "only about " << std::lround(in_contact)
              << " surface points of the whole body are in contact (a contact radius under two "
                 "cells): the force and pressures carry a large discretisation error; refine near "
                 "the contact";
            return {"coarse_contact", s.str()};
          }
        return {};
      }

    public:
      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        std::vector<std::pair<std::string, std::string>> found = context.outcome.warnings;
        if (const auto edge = context.engine.output().edge_warning(context.state.sets); !edge.second.empty())
          found.push_back(edge);
        const auto  &scene = context.scene;
        const double nu    = scene.material.poisson_ratio;
        if (scene.body.engine == Engine::finite_element && scene.body.fe.degree == 1 &&
            !scene.body.fe.mean_dilatation && nu >= 0.45)
          {
            std::ostringstream s;
            s << "degree-1 elements lock as nu -> 0.5 (here nu = " << nu
              << "; at nu = 0.499 the force came out about twice the half-space answer, "
                 "degree 2 within 13 %): set Body/Finite element/Volumetric strain = mean "
                 "dilatation, or Degree = 2";
            found.push_back({"locking_risk", s.str()});
          }
        if (context.outcome.failure.empty() && context.outcome.result.converged)
          if (auto w = resolution_warning(context); !w.second.empty())
            found.push_back(w);
        std::vector<std::string> lines;
        for (const auto &[code, message] : found)
          {
            summary.warn(code, message);
            lines.push_back("warning: " + message);
          }
        return lines;
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_model_warnings()
  {
    return std::make_unique<ModelWarnings>();
  }
} // namespace dualcontact
