#pragma once

/**
 * @file
 * @brief A sweep's run (Loading/Sweep): the scene's one contact solve taken
 * through each value of the list in turn, from the last point's answer,
 * with a line on the screen, a row of sweep.csv (rewritten whole after
 * each point, so a run that stops keeps the points it solved) and the
 * fields of each point for fields.pvd.
 */

#include <dualcontact/app/contact_solve.h>

namespace dualcontact
{
  struct SweepRun
  {
    ContactSolve        &solve;
    SceneParameters     &scene; ///< the scene @p solve reads: each point changes its Loading
    ContactEngine       &engine;
    const Stamp         &stamp;
    const std::string   &directory;
    bool                 root;
    MPI_Comm             communicator;
    dealii::TimerOutput &timer;
  };

  /**
   * @brief @p scene at its sweep's first point, without checkpoints (sweep.csv
   * keeps the points solved); @p scene itself if it sweeps nothing.
   */
  SceneParameters at_first_point(const SceneParameters &scene);

  /** @brief Solve every point, or up to the first that does not converge. */
  void run_sweep(const SweepRun &run);

  /** @brief sweep.csv of the points: a row each, a column per number measured (rank 0). */
  void write_sweep_table(const std::string &path, const std::string &swept_column,
                         const std::vector<SweepPoint> &points);
} // namespace dualcontact
