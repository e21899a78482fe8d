#pragma once

/**
 * @file
 * @brief Body/Finite element: discretisation, linear solver, the greatest
 * possible contact zone, symmetry, and the body's shape (each shape reads
 * its own subsection, engine/fem/body_shape.h).
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>

namespace dualcontact
{
  class BodyShape;

  enum class LinearSolver
  {
    cg_amg, ///< CG with Trilinos ML given the rigid-body modes
    direct ///< Amesos KLU
  };
  inline const Choices<LinearSolver> linear_solver_choices{
    {{"cg-amg", LinearSolver::cg_amg}, {"direct", LinearSolver::direct}}};

  /** @brief The near null space the AMG is given. */
  enum class AmgModes
  {
    rigid_body, ///< translations and rotations (6 in 3D, 3 in plane strain)
    translations ///< translations only (3, or 2), as deal.II's step-42
  };
  inline const Choices<AmgModes> amg_modes_choices{
    {{"rigid body", AmgModes::rigid_body}, {"translations", AmgModes::translations}}};

  enum class Symmetry
  {
    none,
    half, ///< x1 >= 0
    quarter ///< x1, x2 >= 0
  };
  inline const Choices<Symmetry> symmetry_choices{
    {{"none", Symmetry::none}, {"half", Symmetry::half}, {"quarter", Symmetry::quarter}}};

  struct FiniteElementParameters
  {
    unsigned int dimension; ///< 3, or 2 for plane strain
    unsigned int degree; ///< FE_Q degree, 1 or 2
    bool         mean_dilatation; ///< the volumetric term on the cell-mean divergence (B-bar)
    unsigned int global_refinements;
    unsigned int local_refinements; ///< extra levels near the stamp axis
    double       refinement_radius; ///< [L] where the local refinements go
    LinearSolver linear_solver;
    double       linear_tolerance; ///< residual of each solve, relative to the load's scale
    unsigned int max_linear_iterations;
    unsigned int start_vectors; ///< solutions kept for the projected start (ProjectedStart)
    AmgModes     amg_modes; ///< the AMG's near null space
    double       contact_zone_gap; ///< [L] S_c keeps points whose initial gap is below this
    Symmetry     symmetry;
    std::shared_ptr<const BodyShape> shape; ///< the body the Model names

    /** @brief Declared inside subsection Body. */
    static void declare(dealii::ParameterHandler &prm);
    /** @brief Reads the entries and the shape @p model's own; checks them. */
    void parse(dealii::ParameterHandler &prm, const std::string &model, const EntryLocator &locate);
  };
} // namespace dualcontact
