#include <dualcontact/postprocess/postprocessor.h>

#include <sstream>

namespace dualcontact
{
  namespace
  {
    /**
     * An absolute eps that is large against the pressure's own scale (a
     * scene in other units, a tiny load) stops the run before the pressure
     * settles: say so rather than let "converged" stand alone.
     */
    class ToleranceCheck : public Postprocessor
    {
    public:
      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const MonitorSettings &monitor = context.scene.solver.monitor;
        const bool             local   = monitor.stopping_rule == StoppingRule::local;
        const Vector<double>   p       = context.state.normal_traction();
        const double           scale   = local ? p.linfty_norm() : p.l1_norm();
        if (monitor.relative_tolerance || !context.outcome.result.converged || !(scale > 0) ||
            monitor.tolerance <= 1e-3 * scale)
          return {};
        std::ostringstream w;
        w << "Solver/Tolerance = " << monitor.tolerance << " is " << monitor.tolerance / scale
          << " times the pressure's own scale " << scale << " (" << (local ? "max |p|" : "||p||")
          << "): the run may have stopped before the pressure settled; lower it, or set "
             "Solver/Tolerance meaning = relative";
        summary.warn("coarse_tolerance", w.str());
        return {"warning: " + w.str()};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_tolerance_check()
  {
    return std::make_unique<ToleranceCheck>();
  }
} // namespace dualcontact
