#include <dualcontact/app/nested_start.h>
#include <dualcontact/iteration/scheme.h>

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace dualcontact
{
  bool nested_start_applies(const SceneParameters &scene)
  {
    const NestedStart choice = scene.solver.nested_start;
    const bool        wanted = choice == NestedStart::on ||
                        (choice == NestedStart::automatic && scene.body.fe.dimension == 2);
    return wanted && scene.body.engine == Engine::finite_element && scene.loading.mode == LoadingMode::depth &&
           scene.body.fe.global_refinements > 0 &&
           scheme_registry().traits(scene.solver.scheme).starts_from_contact_set;
  }

  std::vector<bool> first_set_of_area(const Vector<double> &gap, const Vector<double> &areas, const double area)
  {
    std::vector<unsigned int> order(gap.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](const unsigned int a, const unsigned int b) { return gap[a] < gap[b]; });
    std::vector<bool> in_contact(gap.size(), false);
    if (order.empty())
      return in_contact;
    const double same = 1e-12 * std::abs(gap[order.front()]);
    double       taken = 0;
    for (unsigned int first = 0, end = 0; first < order.size() && gap[order[first]] <= 0; first = end)
      {
        // The group of points at this gap, and its area.
        double group = 0;
        for (end = first; end < order.size() && gap[order[end]] <= gap[order[first]] + same; ++end)
          group += areas[order[end]];
        if (taken + 0.5 * group > area)
          break;
        for (unsigned int i = first; i < end; ++i)
          in_contact[order[i]] = true;
        taken += group;
      }
    return in_contact;
  }

  namespace
  {
    /** The scene one global refinement coarser, quiet: no files, no checkpoints. */
    SceneParameters coarser(const SceneParameters &scene)
    {
      SceneParameters coarse = scene;
      coarse.body.fe.global_refinements -= 1;
      coarse.output.checkpoint_interval = -1;
      coarse.output.write_vtu           = false;
      coarse.output.profile_iterations.clear();
      coarse.output.field_iterations.clear();
      return coarse;
    }

    /**
     * The contact area of the scene @p coarse, solved (from its own coarser
     * levels where they apply), its solves recorded in @p fine; nothing when
     * it has none to hand over.
     */
    std::optional<double> coarse_contact_area(const NestedStartContext &context, const SceneParameters &coarse,
                                              RunOutcome &fine)
    {
      // Its own timer: the fine run's are running (the contact solve's, which this time belongs to).
      dealii::TimerOutput            timer(context.screen, dealii::TimerOutput::never,
                                           dealii::TimerOutput::wall_times);
      const unsigned int             refinements = coarse.body.fe.global_refinements;
      std::unique_ptr<ContactEngine> engine;
      try
        {
          engine = make_engine({coarse, context.scene_file, context.stamp, context.communicator,
                                context.locate, timer});
        }
      catch (const InputError &e)
        {
          // A mesh too coarse for the scene (no node of S_c within the
          // contact zone gap): every rank finds it, on the same data.
          if (context.root)
            context.screen << "  nested start, " << refinements
                           << " global refinements: not used, the coarser mesh does not fit the scene: "
                           << e.what() << std::endl;
          return {};
        }
      if (context.root)
        context.screen << "  nested start, " << refinements << " global refinements: " << engine->describe()
                       << std::endl;
      ContactSolve solve(coarse, *engine, context.stamp, "", context.root, context.screen);
      if (nested_start_applies(coarse))
        solve.guess_first_contact(nested_start(context, coarse));
      solve.run(timer);
      fine.nested_levels = solve.outcome.nested_levels;
      fine.nested_levels.emplace_back(engine->body().n_points(), solve.outcome.iterations);
      const SurfaceState state = solve.final_state();
      double             area  = 0;
      for (unsigned int k = 0; k < state.traction.n_points(); ++k)
        area += state.sets.in_contact(k) ? engine->body().point_areas()[k] : 0.;
      const bool converged = solve.outcome.result.converged;
      if (context.root)
        context.screen << "  nested start, " << refinements << " global refinements: "
                       << solve.outcome.iterations << " iterations, contact area " << format_number(area, 4)
                       << (converged ? "" : "; not converged, not used: " + solve.outcome.result.stop_reason)
                       << std::endl;
      if (!converged)
        return {};
      return area;
    }
  } // namespace

  ContactSolve::ContactGuess nested_start(const NestedStartContext &context, const SceneParameters &scene)
  {
    return [&context, coarse = coarser(scene)](const Vector<double> &gap, const Vector<double> &areas,
                                               RunOutcome &fine) -> std::optional<std::vector<bool>> {
      if (const auto area = coarse_contact_area(context, coarse, fine))
        return first_set_of_area(gap, areas, *area);
      return {};
    };
  }
} // namespace dualcontact

