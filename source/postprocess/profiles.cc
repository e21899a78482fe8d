#include <dualcontact/postprocess/postprocessor.h>

#include <cmath>

namespace dualcontact
{
  namespace
  {
    /** profile_final.csv: the fields along the diameter, with Hertz's beside them;
        profile_across.csv across it, with friction. */
    class Profiles : public Postprocessor
    {
    public:
      std::vector<std::string> execute(const RunContext &context, Summary &) override
      {
        // Profiles may need an operator application: every rank takes part.
        Columns columns = context.engine.output().profile(context.state, context.constraint);
        if (const auto hertz = hertz_reference(context))
          {
            const double E_star = context.scene.material.contact_modulus();
            std::vector<double> hp, hu;
            for (const double xi : columns[0].second)
              {
                hp.push_back(hertz->pressure(std::abs(xi)));
                hu.push_back(hertz->displacement(std::abs(xi), E_star));
              }
            columns.emplace_back("hertz_pressure", hp);
            columns.emplace_back("hertz_u_z", hu);
          }
        if (context.root)
          write_csv(context.directory + "/profile_final.csv", columns);
        // With friction, across the rolling direction too (the paper's Fig. 5).
        if (context.state.traction.n_components() > 1)
          {
            const Columns across = context.engine.output().cross_profile(context.state, context.constraint);
            if (context.root && !across.empty())
              write_csv(context.directory + "/profile_across.csv", across);
          }
        return {};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_profiles()
  {
    return std::make_unique<Profiles>();
  }
} // namespace dualcontact
