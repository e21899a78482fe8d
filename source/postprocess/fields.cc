#include <dualcontact/postprocess/postprocessor.h>

namespace dualcontact
{
  namespace
  {
    /** The engine's field files for ParaView, unless the run failed in a solve. */
    class Fields : public Postprocessor
    {
    public:
      std::vector<std::string> execute(const RunContext &context, Summary &) override
      {
        if (context.scene.output.write_vtu && context.outcome.failure.empty() &&
            (context.engine.fields_on_every_rank() || context.root))
          context.engine.write_fields(context.directory, context.state, context.constraint);
        return {};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_fields()
  {
    return std::make_unique<Fields>();
  }
} // namespace dualcontact
