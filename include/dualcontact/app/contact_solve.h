#pragma once

/**
 * @file
 * @brief The contact solve of one scene: the form, the scheme and the
 * driver loop, along the load path the scene asks for — at a depth or a
 * force, then sideways in steps (static friction) or rolled to a steady
 * state (loading/rolling.h), with history.csv, progress lines and
 * checkpoints as it goes; or from a checkpoint on (--resume).
 */

#include <dualcontact/app/checkpoint.h>
#include <dualcontact/app/progress.h>
#include <dualcontact/contact/formulation.h>
#include <dualcontact/engine/engine.h>
#include <dualcontact/iteration/scheme.h>
#include <dualcontact/loading/force_control.h>
#include <dualcontact/output/history.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <functional>
#include <memory>
#include <optional>

namespace dualcontact
{
  class ContactSolve
  {
  public:
    /**
     * With @p resume, go on from that checkpoint instead of the start: its
     * iterate, its place on the load path and its step; history.csv keeps
     * its rows before the checkpoint. InputError if it does not fit this
     * scene's surface. An empty @p directory writes no files (history,
     * checkpoints): a nested start's coarser solve.
     */
    ContactSolve(const SceneParameters &scene, ContactEngine &engine, const Stamp &stamp,
                 const std::string &directory, bool root, std::ostream &screen,
                 const std::optional<Checkpoint> &resume = {});

    /**
     * @brief Where the first solve gets its expected contact set (the
     * nested start), given the points' gaps and areas: called once, inside
     * run(), so that its time is the contact solve's; it may record in the
     * outcome, and return nothing to leave the scheme its own start. Not
     * called when resuming.
     */
    using ContactGuess = std::function<std::optional<std::vector<bool>>(
      const Vector<double> &gap, const Vector<double> &areas, RunOutcome &)>;
    void guess_first_contact(ContactGuess source) { first_contact = std::move(source); }

    /**
     * @brief Solve, catching a failed linear solve into the outcome. Called
     * again after the scene's load has changed (a sweep's next point), it
     * solves from the last answer, with the step rho it found; the
     * outcome's counts go on from the last.
     */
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
    double                             constraint_depth; ///< the depth @p constraint is for
    std::unique_ptr<Formulation>       form;
    std::unique_ptr<Scheme>            scheme;
    std::unique_ptr<HistoryWriter>     history;
    ProgressReport                     progress;
    ContactGuess                       first_contact;
    SurfaceField                       x;
    unsigned int                       next_iteration = 0;
    std::optional<RollingKinematics>   rolling;
    std::optional<Checkpoint>          resumed; ///< the checkpoint this run goes on from
    SolveStage                         stage      = SolveStage::normal;
    unsigned int                       stage_step = 0;
    std::chrono::steady_clock::time_point last_checkpoint = std::chrono::steady_clock::now();

    /** The stored tangential target if resuming in @p at, step @p step; consumed by the call. */
    std::optional<SurfaceField> resumed_target(SolveStage at, unsigned int step);
    /** checkpoint.txt, when Output/Checkpoint interval has passed since the last, or @p now (rank 0). */
    void write_checkpoint_if_due(unsigned int iteration, bool now);
    /** The step rho: the checkpoint's, the scene's, or its fraction of the estimated stable limit (with progress lines). */
    double first_step();
    void resume_from(const Checkpoint &checkpoint);
    bool solved_before = false; ///< run() has been called: the next call starts from its answer
    /** The normal stage of the first run(): from the nested start or the checkpoint. */
    void solve_first();
    /** The normal stage of a later run(), at the scene's new load. */
    void solve_from_last_answer();

    /** One inner iteration at approach @p depth, counted as load step @p step. */
    DepthSolve solve_at_depth(double depth, unsigned int step);
    /**
     * The depth whose force is Loading/Force (or whose mean gap is
     * Loading/Mean gap), searched from @p initial_depth (@p near_target: the
     * answer of a nearby problem), with load steps counted from
     * @p first_load_step.
     */
    IterationResult hold_load(double initial_depth, unsigned int first_load_step, bool near_target);
    /** The area mean of the deformed gap over the contact points, now. */
    double mean_gap() const;
    /** One tangential or rolling step: at the depth so far, or the load's under force control. */
    IterationResult solve_stage_step();
    /** The static tangential problem: the stamp moved sideways in steps. */
    void shift_tangentially(unsigned int first_step);
    /** Rolling to a steady state; for free rolling, at the creepage with F_x = 0. */
    void roll();
    /** March one cell per step until the traction stops changing; false if not. */
    bool march_to_steady_state();
    /** The longitudinal force of the current state, F_x. */
    double longitudinal_force() const;
    void   observe(const IterationRecord &record, const SurfaceState &state);
    /** Whether Output/Field iterations asks for this iterate's fields. */
    bool fields_wanted(unsigned int iteration) const;
    /** The fields of this iterate, if Output/Field iterations asks for them. */
    void write_iteration_fields(unsigned int iteration, const SurfaceState &state);
  };
} // namespace dualcontact
