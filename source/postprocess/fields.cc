#include <dualcontact/output/files.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <chrono>

namespace dualcontact
{
  namespace
  {
    /** A sweep's points before the last, by the value swept. */
    std::vector<std::pair<double, std::string>> sweep_files(const RunOutcome &outcome)
    {
      std::vector<std::pair<double, std::string>> files;
      for (const auto &point : outcome.sweep_points)
        if (!point.field_file.empty())
          files.emplace_back(point.value, point.field_file);
      return files;
    }

    /** The value of the swept entry at the final state (the point last solved for). */
    double swept_value(const RunContext &context)
    {
      const LoadingParameters &loading = context.scene.loading;
      switch (loading.sweep.quantity)
        {
          case SweepQuantity::force:
            return loading.force;
          case SweepQuantity::longitudinal_creepage:
            return context.outcome.longitudinal_creepage; // found, for free rolling
          case SweepQuantity::lateral_creepage:
            return loading.rolling.lateral_creepage;
          case SweepQuantity::spin_creepage:
            return loading.rolling.spin_creepage;
          default:
            return loading.depth;
        }
    }

    /**
     * The engine's field files for ParaView, unless the run failed in a
     * solve, and fields.pvd listing them with those of the iterations
     * written during the solve, by iteration number (the final fields at
     * the last one); in a sweep, its points' files by the value swept.
     * A run whose solve failed lists the iterates it wrote.
     */
    class Fields : public Postprocessor
    {
    public:
      std::vector<SummaryKey> keys() const override
      {
        return {{"field_files_seconds", "timings", "[s]",
                 "writing the final field files and fields.pvd (Output/Write VTU)"}};
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        if (!context.scene.output.write_vtu || !(context.engine.output().fields_on_every_rank() || context.root))
          return {};
        const auto start = std::chrono::steady_clock::now();
        const bool sweep = context.scene.loading.sweep.active();
        std::vector<std::pair<double, std::string>> files = sweep ? sweep_files(context.outcome) :
                                                                    context.outcome.field_files;
        if (context.outcome.failure.empty())
          {
            // An iterate written at the last iteration is the final state: list it once.
            const double last = sweep ? swept_value(context) : context.outcome.iterations;
            if (!sweep && !files.empty() && files.back().first >= last)
              files.pop_back();
            files.emplace_back(last, context.engine.output().write_fields(context.directory, context.state,
                                                                 context.constraint));
          }
        if (context.root && !files.empty())
          write_pvd_record(context.directory + "/fields.pvd", files);
        summary.add("field_files_seconds",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return {};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_fields()
  {
    return std::make_unique<Fields>();
  }
} // namespace dualcontact
