#include <dualcontact/postprocess/postprocessor.h>

#include <iomanip>
#include <sstream>

// Every postprocessor, in the order their keys and lines appear; each file
// of this folder defines its make_<name>().
#define DUALCONTACT_POSTPROCESSORS(X) \
  X(contact_measures)                 \
  X(closed_form_comparison)           \
  X(friction)                         \
  X(rolling)                          \
  X(tolerance_check)                  \
  X(model_warnings)                   \
  X(profiles)                         \
  X(fields)                           \
  X(sweep)                            \
  X(run_info)                         \
  X(spectrum)

namespace dualcontact
{
#define DUALCONTACT_DECLARE(name) std::unique_ptr<Postprocessor> make_##name();
  DUALCONTACT_POSTPROCESSORS(DUALCONTACT_DECLARE)
#undef DUALCONTACT_DECLARE

  std::vector<std::unique_ptr<Postprocessor>> make_postprocessors()
  {
    std::vector<std::unique_ptr<Postprocessor>> list;
#define DUALCONTACT_ADD(name) list.push_back(make_##name());
    DUALCONTACT_POSTPROCESSORS(DUALCONTACT_ADD)
#undef DUALCONTACT_ADD
    return list;
  }

  std::vector<std::unique_ptr<Postprocessor>> make_answer_postprocessors()
  {
    std::vector<std::unique_ptr<Postprocessor>> list;
    list.push_back(make_contact_measures());
    list.push_back(make_closed_form_comparison());
    list.push_back(make_friction());
    list.push_back(make_rolling());
    return list;
  }

  std::optional<ClosedForms::Hertz> hertz_reference(const RunContext &context)
  {
    // In plane strain the "area" is a length and Hertz's point contact does
    // not apply; nor does it to a period, whose depth is another one and
    // whose neighbours press too.
    const auto &body = context.scene.body;
    if (context.engine.plane_strain() || (body.engine == Engine::half_space && body.half_space.periodic))
      return {};
    double curvature = 0;
    for (const double radius : {context.stamp.hertz_radius(), context.engine.contact_surface_radius()})
      if (radius > 0)
        curvature += 1. / radius;
    if (curvature == 0)
      return {};
    const auto  &scene  = context.scene;
    const double R      = 1. / curvature;
    const double E_star = scene.material.contact_modulus();
    if (scene.loading.mode == LoadingMode::force)
      return ClosedForms::hertz_from_force(R, scene.loading.force, E_star);
    return ClosedForms::hertz_from_depth(R, context.outcome.depth, E_star);
  }

  std::string format_number(const double v, const int digits)
  {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
  }
} // namespace dualcontact
