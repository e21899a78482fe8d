#include <dualcontact/engine/engine.h>

namespace dualcontact
{
  std::unique_ptr<ContactEngine> make_engine(const EngineContext &context)
  {
    if (context.scene.body.engine == Engine::half_space)
      return make_halfspace_engine(context);
    return make_fem_engine(context);
  }

  double section_seconds(const dealii::TimerOutput &timer, const std::string &name)
  {
    const auto times = timer.get_summary_data(dealii::TimerOutput::total_wall_time);
    const auto it    = times.find(name);
    return it == times.end() ? 0. : it->second;
  }
} // namespace dualcontact
