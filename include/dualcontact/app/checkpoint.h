#pragma once

/**
 * @file
 * @brief checkpoint.txt: where a contact solve stood, written every so
 * often (Output/Checkpoint interval) so that `dualcontact --resume DIR`
 * continues an interrupted run to the same answer.
 *
 * What the iteration needs to go on is the surface iterate (the pressure,
 * or the normal displacement of the dual form, with the tangential
 * components under friction), where on the load path the run was, the step
 * rho in use and, with friction, the tangential target of the load or
 * rolling step. Scheme memory (CG directions, Anderson secants) is not
 * kept: it restarts from the iterate, which changes the path, not the
 * answer. Surface fields are the same on every rank, so rank 0 writes the
 * file and every rank reads it.
 */

#include <dualcontact/contact/surface_field.h>

#include <optional>
#include <string>

namespace dualcontact
{
  /** @brief The part of the load path a checkpoint was taken in. */
  enum class SolveStage
  {
    normal,     ///< pressed in: at the depth, or finding it for the force
    tangential, ///< the static tangential shift, step stage_step
    rolling     ///< rolling: directly, or marching step stage_step
  };

  struct Checkpoint
  {
    SolveStage   stage      = SolveStage::normal;
    unsigned int stage_step = 0; ///< the tangential or march step in progress, 1-based; 0 if none
    unsigned int iteration  = 0; ///< the record's number, as history.csv counts
    unsigned int load_steps = 1;
    double       depth      = 0;
    double       step_size  = 0; ///< rho in use, so that a resumed run need not estimate it again
    double       creepage   = 0; ///< the longitudinal creepage in use (rolling)
    SurfaceField iterate;
    std::optional<SurfaceField> tangential_target; ///< of the step in progress (friction)
  };

  /** @brief Write @p c to @p path whole or not at all (OutputError if not). */
  void write_checkpoint(const std::string &path, const Checkpoint &c);

  /** @brief Read a checkpoint; a missing or damaged file is an InputError naming it. */
  Checkpoint read_checkpoint(const std::string &path);

  /** @brief "checkpoint.txt", the file's name within the output directory. */
  inline const char *checkpoint_file_name() { return "checkpoint.txt"; }
} // namespace dualcontact
