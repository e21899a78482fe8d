#pragma once

/**
 * @file
 * @brief What is made of a finished run: each postprocessor adds its keys to
 * summary.json, may write files, and gives its lines for the screen. They run
 * in the order make_postprocessors() lists them, on every rank (some need
 * collective work); files are written by rank 0 unless the engine writes a
 * piece on every rank.
 */

#include <dualcontact/engine/engine.h>
#include <dualcontact/iteration/monitor.h>
#include <dualcontact/output/summary_schema.h>
#include <dualcontact/postprocess/closed_forms.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dualcontact
{
  /** @brief One solved point of a sweep (Loading/Sweep). */
  struct SweepPoint
  {
    double       value = 0; ///< of the swept entry (the creepage found, for free rolling)
    bool         free_rolling = false;
    unsigned int iterations = 0; ///< the point's share of the run's iterations
    /** The numbers summary.json would hold for this point, by key. */
    std::vector<std::pair<std::string, double>> measures;
    std::string  field_file; ///< within the output directory; empty if none was written
  };

  /** @brief How the contact solve went. */
  struct RunOutcome
  {
    IterationResult result; ///< of the last inner iteration, or the force loop's verdict
    unsigned int    iterations = 0; ///< over all load steps
    unsigned int    load_steps = 1;
    double          depth      = 0;
    double          step       = 0; ///< rho as used
    std::string     failure; ///< a linear solver's message, empty if none failed
    double          contact_solve_seconds = 0;
    unsigned int    rolling_steps = 0; ///< rolling steps (cells) marched, over all creepages
    unsigned int    creepage_updates = 0; ///< free rolling: steady states solved for
    double          longitudinal_creepage = 0; ///< xi used (found, for free rolling)
    /** The nested start's coarser solves, coarsest first: (contact nodes, iterations). */
    std::vector<std::pair<unsigned long, unsigned int>> nested_levels;
    /** Found during the solve (a file that could not be written), as {code, message}. */
    std::vector<std::pair<std::string, std::string>> warnings;
    /** Field files written at iterations (Output/Field iterations): (iteration, file). */
    std::vector<std::pair<double, std::string>> field_files;
    std::vector<SweepPoint> sweep_points; ///< a sweep's points solved, in order
    bool            files_complete = true; ///< false if a file written during the solve (history, profiles) could not be
    std::chrono::steady_clock::time_point started; ///< when the run began
  };

  /** @brief Everything a postprocessor may look at. */
  struct RunContext
  {
    const SceneParameters   &scene;
    ContactEngine           &engine;
    const Stamp             &stamp;
    const SurfaceState      &state;
    const ContactConstraint &constraint;
    const RunOutcome        &outcome;
    const std::string       &directory;
    bool                     root;
    MPI_Comm                 communicator;
  };

  /**
   * @brief Hertz's answer for this scene, if it has one: a curved stamp or a
   * curved body (1/R = 1/R_stamp + 1/R_body), in 3D; at the prescribed force
   * when the force is prescribed, else at the depth reached.
   */
  std::optional<ClosedForms::Hertz> hertz_reference(const RunContext &context);

  class Postprocessor
  {
  public:
    virtual ~Postprocessor() = default;
    /** @brief Add keys to @p summary; return the lines for the screen. */
    virtual std::vector<std::string> execute(const RunContext &context, Summary &summary) = 0;
    /**
     * @brief The keys execute() writes, with their section, unit and
     * meaning: its part of summary.json's schema (output/summary_schema.h).
     */
    virtual std::vector<SummaryKey> keys() const { return {}; }
  };

  /** @brief Every postprocessor, in the order their lines appear. */
  std::vector<std::unique_ptr<Postprocessor>> make_postprocessors();

  /**
   * @brief Those that measure the answer (summary.json's solution section
   * and its closed-form references), and write no file: what a sweep
   * records of each point.
   */
  std::vector<std::unique_ptr<Postprocessor>> make_answer_postprocessors();

  /** @brief @p v with @p digits significant digits, as the screen shows numbers. */
  std::string format_number(double v, int digits = 6);
} // namespace dualcontact
