#pragma once

/**
 * @file
 * @brief The scene: everything a parameter file says, one struct per
 * subsection, each with declare() and parse(). Units are those of the user's
 * consistent system (length L, stress S); see doc/conventions.md.
 */

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace dualcontact
{
  using dealii::ParameterHandler;

  /** @brief A finite body meshed with finite elements. */
  struct FiniteElementParameters
  {
    unsigned int dimension; ///< 3, or 2 for plane strain
    unsigned int degree; ///< FE_Q degree, 1 or 2
    unsigned int global_refinements;
    unsigned int local_refinements; ///< extra levels near the stamp axis
    double       refinement_radius; ///< [L] where the local refinements go
    std::string  linear_solver; ///< "cg-amg" or "direct"
    double       linear_tolerance; ///< relative residual of each solve
    unsigned int max_linear_iterations;
    double       contact_zone_gap; ///< [L] S_c keeps points whose initial gap is below this
    std::string  symmetry; ///< none | half | quarter
    // Shapes
    double      block_width; ///< [L] side of the block (x1, x2)
    double      block_height; ///< [L] thickness along x3
    double      hemisphere_radius; ///< [L]
    double      cylinder_radius; ///< [L]
    double      cylinder_length; ///< [L] along x3
    std::string mesh_file; ///< gmsh .msh
    unsigned int contact_boundary_id, fixed_boundary_id;
  };

  /** @brief Which elastic body, and how it is discretised. */
  struct BodyParameters
  {
    /** half-space | block | cylinder | hemisphere | gmsh */
    std::string model;
    FiniteElementParameters fe;
    /** Side l of the square grid that encloses the greatest possible contact zone [L]. */
    double grid_side;
    /** Cells M along each side of the grid. */
    unsigned int grid_cells;
    /** How the influence matrix is applied: "dense", "fft" or "automatic". */
    std::string influence_application;

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief Linear isotropic elasticity of the body. */
  struct MaterialParameters
  {
    double shear_modulus; ///< G, the paper's mu [S]
    double poisson_ratio; ///< nu, in (-1, 0.5]

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief Geometry of the rigid stamp. */
  struct StampParameters
  {
    std::string shape; ///< sphere | paraboloid | flat punch | expression
    double      radius; ///< sphere/paraboloid radius R, or punch radius a [L]
    std::string profile; ///< expression f(x,y) >= 0 of the stamp surface height [L]

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief How the stamp is driven. */
  struct LoadingParameters
  {
    std::string mode; ///< "depth" or "force"
    double      depth; ///< delta: approach of the stamp [L]
    double      force; ///< total normal force, for mode = force [S L^2]
    double      force_tolerance; ///< relative tolerance on the force
    unsigned int max_load_steps; ///< outer iterations on delta

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief The contact formulation. */
  struct ContactParameters
  {
    std::string algorithm; ///< "primal" (Section 1) or "dual" (Section 2)
    std::string condition; ///< "normal gap" or "linearized" (the two of (4.1))

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief The projected (Uzawa) iteration. */
  struct SolverParameters
  {
    double       step_size; ///< rho, absolute or a fraction of the stable limit
    std::string  step_size_meaning; ///< "absolute" | "fraction of stable limit"
    double       initial_pressure; ///< magnitude of the uniform p^0 [S]
    double       tolerance; ///< eps [S] (local rule) or [S] summed over cells (global rules)
    std::string  tolerance_meaning; ///< "absolute" | "relative" (to the pressure's own scale)
    std::string  stopping_rule; ///< "local" | "global change" | "global norm change"
    unsigned int max_iterations;
    double       divergence_factor; ///< stop when the change grows by this factor
    std::string  scheme; ///< "first order" or "accelerated"

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /** @brief What is written, and where. */
  struct OutputParameters
  {
    std::string               directory; ///< empty: output/<scene name>
    std::vector<unsigned int> profile_iterations; ///< iterations whose profiles are kept
    bool                      write_vtu;
    bool                      print_timings;

    static void declare(ParameterHandler &prm);
    void        parse(ParameterHandler &prm);
  };

  /**
   * @brief Tells where an entry ("Subsection/Entry") got its value, as
   * "file:line", "--set" or "file" (default in force); used in messages.
   */
  using EntryLocator = std::function<std::string(const std::string &)>;

  /** @brief A whole scene. */
  struct SceneParameters
  {
    BodyParameters     body;
    MaterialParameters material;
    StampParameters    stamp;
    LoadingParameters  loading;
    ContactParameters  contact;
    SolverParameters   solver;
    OutputParameters   output;

    static void declare(ParameterHandler &prm);

    /**
     * @brief Read the values and check what the patterns cannot (open
     * intervals, relations between entries). Errors are InputError naming
     * the place @p locate gives, and the entry.
     */
    void parse(ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
