#include <dualcontact/output/files.h>
#include <dualcontact/postprocess/postprocessor.h>

namespace dualcontact
{
  namespace
  {
    /**
     * The engine's field files for ParaView, unless the run failed in a
     * solve, and fields.pvd listing them with those of the iterations
     * written during the solve, by iteration number (the final fields at
     * the last one). A run whose solve failed lists the iterates it wrote.
     */
    class Fields : public Postprocessor
    {
    public:
      std::vector<std::string> execute(const RunContext &context, Summary &) override
      {
        if (!context.scene.output.write_vtu || !(context.engine.fields_on_every_rank() || context.root))
          return {};
        std::vector<std::pair<double, std::string>> files = context.outcome.field_files;
        if (context.outcome.failure.empty())
          {
            // An iterate written at the last iteration is the final state: list it once.
            const double last = context.outcome.iterations;
            if (!files.empty() && files.back().first >= last)
              files.pop_back();
            files.emplace_back(last, context.engine.write_fields(context.directory, context.state,
                                                                 context.constraint));
          }
        if (context.root && !files.empty())
          write_pvd_record(context.directory + "/fields.pvd", files);
        return {};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_fields()
  {
    return std::make_unique<Fields>();
  }
} // namespace dualcontact
