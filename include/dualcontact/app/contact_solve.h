#pragma once

/**
 * @file
 * @brief The contact solve of one scene: the form, the scheme and the
 * driver loop, along the load path the scene asks for — at a depth or a
 * force, then sideways in steps (static friction) or rolled to a steady
 * state (loading/rolling.h), with history.csv and progress lines as it goes.
 */

#include <dualcontact/app/progress.h>
#include <dualcontact/contact/formulation.h>
#include <dualcontact/engine/engine.h>
#include <dualcontact/iteration/scheme.h>
#include <dualcontact/loading/force_control.h>
#include <dualcontact/output/history.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <memory>
#include <optional>

namespace dualcontact
{
  class ContactSolve
  {
  public:
    ContactSolve(const SceneParameters &scene, ContactEngine &engine, const Stamp &stamp,
                 const std::string &directory, bool root, std::ostream &screen);

    /** @brief Solve, catching a failed linear solve into the outcome. */
    void run(dealii::TimerOutput &timer);

    /** @brief The final state; zeros if a solve failed before the first one existed. */
    SurfaceState final_state() const;

    const ContactConstraint &final_constraint() const { return constraint; }

    RunOutcome outcome;

  private:
    const SceneParameters             &scene;
    ContactEngine                     &engine;
    const Stamp                       &stamp;
    const std::string                  directory;
    const bool                         root;
    ContactConstraint                  constraint;
    std::unique_ptr<Formulation>       form;
    std::unique_ptr<Scheme>            scheme;
    std::unique_ptr<HistoryWriter>     history;
    ProgressReport                     progress;
    SurfaceField                       x;
    unsigned int                       next_iteration = 0;
    std::optional<RollingKinematics>   rolling;

    /** One inner iteration at approach @p depth, counted as load step @p step. */
    DepthSolve solve_at_depth(double depth, unsigned int step);
    void       solve_for_force();
    /** The static tangential problem: the stamp moved sideways in steps. */
    void shift_tangentially();
    /** Rolling to a steady state; for free rolling, at the creepage with F_x = 0. */
    void roll();
    /** March one cell per step until the traction stops changing; false if not. */
    bool march_to_steady_state();
    /** The longitudinal force of the current state, F_x. */
    double longitudinal_force() const;
    void   observe(const IterationRecord &record, const SurfaceState &state);
    /** The fields of this iterate, if Output/Field iterations asks for them. */
    void write_iteration_fields(unsigned int iteration, const SurfaceState &state);
  };
} // namespace dualcontact
