#pragma once

/**
 * @file
 * @brief Checks of an imported coarse mesh before anything is built on it:
 * one element family, no degenerate or inverted (tangled) cells, no two
 * nodes at one point. Each failure is an input error naming the mesh file,
 * the cell or node and what to do, raised the same on every rank (the
 * whole mesh is on every rank).
 */

#include <dualcontact/base/input_error.h>

#include <deal.II/grid/tria.h>

#include <string>

namespace dualcontact
{
  /**
   * @brief Throws an InputError at @p entry when @p tria is not a mesh the
   * FEM engine can work on; @p file names it in the message.
   */
  template <int dim>
  void check_imported_mesh(const dealii::Triangulation<dim> &tria, const std::string &file,
                           const EntryLocator &locate, const std::string &entry);
} // namespace dualcontact
