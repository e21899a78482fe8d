// The rolling stage of ContactSolve: the steady state, directly or by
// marching, and free rolling's search for the creepage with F_x = 0.
#include <dualcontact/app/contact_solve.h>
#include <dualcontact/loading/free_rolling.h>
#include <dualcontact/postprocess/closed_forms.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  double ContactSolve::longitudinal_force() const
  {
    return tangential_force(form->state().traction, constraint, engine.body().point_areas(),
                            engine.symmetry_factor())[0];
  }

  void ContactSolve::roll()
  {
    const RollingParameters &parameters = scene.loading.rolling;
    rolling.emplace(parameters, engine.rolling_path(), stamp, scene.stamp.radius, outcome.depth);
    stage = SolveStage::rolling;
    const bool resuming = resumed && resumed->stage == SolveStage::rolling;
    if (parameters.mode != RollingMode::free)
      {
        march_to_steady_state();
        outcome.longitudinal_creepage = rolling->longitudinal_creepage();
        outcome.creepage_updates      = 0; // a sweep's free point before this one had some
        return;
      }
    // The first secant step from Kalker's linear slope, dF_x/dxi = -G c^2 C11
    // with Kalker's combined G and nu (2 G and nu for a rigid stamp; c^2 the
    // contact area over pi).
    double area = 0;
    for (unsigned int k = 0; k < form->n_points(); ++k)
      area += form->state().sets.in_contact(k) ? engine.body().point_areas()[k] : 0.;
    const double c11   = ClosedForms::kalker_circular(scene.material.combined_poisson_ratio()).c11;
    const double slope = -scene.material.combined_shear_modulus() * (area / M_PI) * c11;
    // The force the contact can carry (f P, or g A): the tolerance on F_x is its share.
    const double force_limit = scene.contact.law->friction_bound().limit(
      total_normal_force(form->state().traction, constraint, engine.body().point_areas(), engine.symmetry_factor()),
      engine.symmetry_factor() * area);
    const auto found = find_free_rolling_creepage(
      resuming ? resumed->creepage : parameters.longitudinal_creepage, slope, parameters.free_force_tolerance * force_limit,
      parameters.max_creepage_updates, [this](const double xi) -> std::optional<double> {
        rolling->set_longitudinal_creepage(xi);
        if (!march_to_steady_state())
          return {};
        if (root)
          std::cout << "  free rolling: creepage " << std::setprecision(6) << xi << ", F_x "
                    << longitudinal_force() << std::endl;
        return longitudinal_force();
      });
    outcome.creepage_updates      = found.updates;
    outcome.longitudinal_creepage = found.creepage;
    if (outcome.result.converged && !found.converged)
      {
        outcome.result.converged   = false;
        outcome.result.stop_reason = "free rolling: F_x did not vanish within the creepage updates";
      }
  }

  bool ContactSolve::march_to_steady_state()
  {
    const RollingParameters &parameters = scene.loading.rolling;
    if (parameters.method == RollingMethod::direct)
      {
        form->set_target_rule(
          [this](const SurfaceState &state) { return rolling->target(state, constraint); },
          [this](const SurfaceField &v) { return rolling->undo_difference(v, constraint); });
        outcome.result = solve_stage_step();
        return outcome.result.converged;
      }
    // Resumed within a march: from its step, with its target (once; free
    // rolling's later creepages march from step 1).
    unsigned int                first = 1;
    std::optional<SurfaceField> stored;
    if (resumed && resumed->stage == SolveStage::rolling && resumed->stage_step > 0)
      {
        first                = resumed->stage_step;
        stored               = resumed_target(SolveStage::rolling, first);
        resumed->stage_step  = 0;
      }
    for (unsigned int step = first; step <= parameters.max_steps; ++step)
      {
        stage_step                         = step;
        const bool         from_checkpoint = step == first && stored;
        const SurfaceField before          = form->state().traction;
        form->set_tangential_target(from_checkpoint ? *stored : rolling->target(form->state(), constraint));
        outcome.result = solve_stage_step();
        ++outcome.rolling_steps;
        if (!outcome.result.converged)
          return false;
        if (from_checkpoint) // the step before the checkpoint is not known: no steadiness test
          continue;
        const SurfaceField &after = form->state().traction;
        double              change = 0, peak = 0;
        for (unsigned int i = 0; i < after.values().size(); ++i)
          change = std::max(change, std::abs(after.values()[i] - before.values()[i]));
        for (unsigned int k = 0; k < after.n_points(); ++k)
          peak = std::max(peak, -after(k, 0));
        const double relative = peak > 0 ? change / peak : 0.;
        if (root)
          {
            std::ostringstream line;
            line << std::setprecision(3) << "rolling step " << step << ": traction change "
                 << relative << " of the peak pressure (steady below "
                 << parameters.steady_tolerance << ")";
            progress.note(line.str());
          }
        if (relative < parameters.steady_tolerance)
          return true;
      }
    outcome.result.converged   = false;
    outcome.result.stop_reason = "rolling step cap: no steady state reached";
    return false;
  }

} // namespace dualcontact
