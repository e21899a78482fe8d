#pragma once

/**
 * @file
 * @brief The nested start of the active-set scheme (doc/theory.md section
 * 9): the same scene solved first on the mesh with one global refinement
 * fewer, and the fine solve's first set made of the same contact area, the
 * points of least gap. The coarser solve starts so in turn, down to the
 * coarse mesh, as full multigrid starts each level from the one below.
 * Hertz's estimate (iteration/active_set.cc) is exact for a paraboloid on
 * a half-space; in plane strain no local rule gives the contact width (the
 * approach depends on the body's size), and a first set off by a fixed
 * fraction of the width takes a step per few rows of nodes to correct: a
 * count that grows with the mesh. From the coarser level's area it is off
 * by about a coarse cell.
 */

#include <dualcontact/app/contact_solve.h>
#include <dualcontact/engine/engine.h>

#include <ostream>
#include <vector>

namespace dualcontact
{
  /** @brief What a coarser level of the scene is made from. */
  struct NestedStartContext
  {
    const std::string  &scene_file;
    const Stamp        &stamp;
    MPI_Comm            communicator;
    const EntryLocator &locate;
    std::ostream       &screen;
    bool                root;
  };

  /**
   * @brief Whether the scene's solve starts from its coarser levels:
   * Solver/Nested start (auto: plane strain), for a scheme that starts
   * from a contact set (Scheme::starts_from_contact_set: the active set)
   * on a finite body with global refinements, at a prescribed depth.
   */
  bool nested_start_applies(const SceneParameters &scene);

  /**
   * @brief The first-contact source for the solve of @p scene: it solves
   * the scene one global refinement coarser (nested in turn while that has
   * global refinements), records the coarser solves in the outcome, and
   * returns first_set_of_area() of the coarse contact area; nothing when
   * the coarser solve did not converge or its mesh does not fit the scene
   * (the fine solve then starts on its own, as it would without the nested
   * start).
   */
  ContactSolve::ContactGuess nested_start(const NestedStartContext &context, const SceneParameters &scene);

  /**
   * @brief The points of least @p gap (all overlapping, gap <= 0) whose
   * @p areas add up to @p area: a point is taken while the sum with half
   * of it stays within @p area. Points of equal gap (to round-off; a ring
   * of a symmetric scene) are taken or left together, so that the set keeps
   * the scene's symmetry.
   */
  std::vector<bool> first_set_of_area(const Vector<double> &gap, const Vector<double> &areas, double area);
} // namespace dualcontact
