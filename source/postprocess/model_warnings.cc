#include <dualcontact/postprocess/postprocessor.h>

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
    public:
      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        std::vector<std::pair<std::string, std::string>> found = context.outcome.warnings;
        if (const auto edge = context.engine.edge_warning(context.state.sets); !edge.second.empty())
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
