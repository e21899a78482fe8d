#include <dualcontact/output/summary_schema.h>

namespace dualcontact
{
  namespace
  {
    // Units: [L] length, [S] stress, forces [S L^2] (per unit thickness,
    // [S L], in plane strain), areas [L^2] ([L] in plane strain).
    const std::vector<SummaryKey> schema_table = {
      {"version", "run", "text", "dualcontact's version"},
      {"git_revision", "run", "text", "the source revision built, or \"unknown\""},
      {"dealii_version", "run", "text", "deal.II's version"},
      {"trilinos_version", "run", "text", "Trilinos' version"},
      {"command_line", "run", "text", "the command as typed"},
      {"scene_file", "run", "text", "the scene file's absolute path"},
      {"mpi_ranks", "run", "count", "MPI processes"},
      {"glibc_tunables", "run", "text", "GLIBC_TUNABLES as the run had it (the dualcontact command adds glibc.malloc.hugetlb=1)"},
      {"engine", "run", "text", "half-space or fem"},
      {"body", "run", "text", "Body/Model"},
      {"algorithm", "run", "text", "primal (on the pressure) or dual (on the normal displacement)"},
      {"condition", "run", "text", "the non-penetration condition (4.1): normal gap or linearized"},
      {"law", "run", "text", "the contact law: frictionless, coulomb or tresca"},
      {"scheme", "run", "text", "the iteration scheme (Solver/Scheme)"},
      {"stamp", "run", "text", "Stamp/Shape"},
      {"loading", "run", "text", "depth or force control"},
      {"rolling_mode", "run", "text", "creepage, kinematic or free (rolling scenes)"},

      {"dimension", "mesh", "count", "2 (plane strain) or 3 (FEM)"},
      {"degree", "mesh", "count", "the finite elements' polynomial degree"},
      {"elements", "mesh", "text", "the element family, as \"Q1 hexahedra\" or \"P2 tetrahedra\""},
      {"dofs", "mesh", "count", "displacement unknowns"},
      {"contact_nodes", "mesh", "count", "nodes of the candidate contact surface S_c"},
      {"symmetry_factor", "mesh", "[-]", "the share of the body modelled is 1/symmetry_factor; forces and areas are for the whole body"},
      {"grid_cells_per_side", "mesh", "count", "M, the half-space grid's cells per side"},
      {"grid_side", "mesh", "[L]", "the half-space grid's side length"},
      {"influence_application", "mesh", "text", "how [B] is applied: fft or dense"},
      {"contact_points", "mesh", "count", "surface points the iteration works on (grid cells or S_c nodes)"},

      {"converged", "solver", "bool", "whether the stopping rule was met"},
      {"exit_status", "solver", "count", "the exit status of a run that ended before its solve or inside a library (2 bad input, 7 out of memory, 1 a library's exit; README's table)"},
      {"error", "solver", "text", "the message of a run that ended before its solve or inside a library"},
      {"stop_reason", "solver", "text", "the stopping rule that ended the run, or what stopped it"},
      {"iterations", "solver", "count", "iterations, over all load and rolling steps"},
      {"nested_start_iterations", "solver", "text", "the nested start's coarser solves, coarsest first: their iterations (not in iterations)"},
      {"nested_start_contact_nodes", "solver", "text", "the nested start's coarser solves, coarsest first: their contact nodes"},
      {"load_steps", "solver", "count", "load steps (force control: depth updates)"},
      {"step_size", "solver", "[S/L] or [L/S]", "the step rho used: [S/L] primal, [L/S] dual"},
      {"operator_applications", "solver", "count", "applications of the body's Green's operator (FEM: elastic solves through the surface operator)"},
      {"linear_solver", "solver", "text", "the FEM linear solver"},
      {"elastic_solves", "solver", "count", "FEM elastic solves, the step estimate's included"},
      {"green_self_factor", "solver", "[-]", "FEM dual preconditioned with the half-space compliance: its self terms' factor, fitted to the body (doc/theory.md section 7; 0 when unused)"},
      {"linear_iterations", "solver", "count", "linear solver iterations over all elastic solves"},
      {"first_solve_iterations", "solver", "count", "FEM: CG iterations of the first (cold) elastic solve (0 with the direct solver); linear_iterations over it is the contact solve's cost in cold solves"},
      {"cg_iterations", "solver", "count", "conjugate-gradient iterations of the half-space dual (inverse of [B])"},
      {"rolling_steps", "solver", "count", "rolling steps (marching method)"},
      {"creepage_updates", "solver", "count", "creepage corrections of free rolling"},
      {"spectrum_steps", "solver", "count", "Lanczos steps the spectrum measure took (at most Output/Spectrum steps; fewer when it found an invariant subspace, and then exact)"},
      {"lambda_min", "solver", "[L/S] or [S/L]", "the smallest eigenvalue of the iteration's linear part on the whole surface: compliance [L/S] primal, stiffness [S/L] dual"},
      {"lambda_max", "solver", "[L/S] or [S/L]", "its largest eigenvalue there; 2 / lambda_max bounds the first-order step"},
      {"condition_number", "solver", "[-]", "lambda_max / lambda_min (Lanczos: a lower bound)"},
      {"moving_points", "solver", "count", "points that move at the solution: in contact (primal), out of contact (dual)"},
      {"moving_lambda_min", "solver", "[L/S] or [S/L]", "the smallest eigenvalue of the linear part restricted to the moving points"},
      {"moving_lambda_max", "solver", "[L/S] or [S/L]", "the largest one there: the step's stability near the solution"},
      {"moving_condition_number", "solver", "[-]", "their ratio: how much round-off in the data can grow in the answer"},

      {"depth", "solution", "[L]", "the indentation delta (found by force control)"},
      {"total_force", "solution", "[S L^2]", "the normal force the stamp exerts"},
      {"max_pressure", "solution", "[S]", "the largest contact pressure"},
      {"centre_pressure", "solution", "[S]", "the contact pressure at the centre x1 = x2 = 0 of the contact plane"},
      {"contact_area", "solution", "[L^2]", "the area in contact"},
      {"contact_radius", "solution", "[L]", "the radius of a disc (half-width in 2d) of that area"},
      {"in_contact", "solution", "bool", "whether any point is in contact"},
      {"max_penetration", "solution", "[L]", "the largest violation of non-penetration at the end (0 when none)"},
      {"friction_coefficient", "solution", "[-]", "Coulomb's f (0 under Tresca's law)"},
      {"friction_bound", "solution", "[S]", "Tresca's g (0 under Coulomb's law)"},
      {"friction_limit", "solution", "[S L^2]",
       "the largest tangential force the contact can carry, f P + g A; the force ratios are over it"},
      {"tangential_force_x", "solution", "[S L^2]", "the tangential force along x1 the stamp exerts"},
      {"tangential_force_y", "solution", "[S L^2]", "the tangential force along x2"},
      {"tangential_force_ratio", "solution", "[-]", "|tangential force| / friction_limit"},
      {"stick_area", "solution", "[L^2]", "the area that sticks"},
      {"slip_area", "solution", "[L^2]", "the area that slips"},
      {"stick_radius", "solution", "[L]", "the radius of a disc of the stick area (plane strain: the half-width of a strip)"},
      {"longitudinal_creepage", "solution", "[-]", "xi, given or found (free rolling)"},
      {"lateral_creepage", "solution", "[-]", "eta"},
      {"spin_creepage", "solution", "[1/L]", "phi"},
      {"creep_force_ratio_x", "solution", "[-]", "F_x / friction_limit"},
      {"creep_force_ratio_y", "solution", "[-]", "F_y / friction_limit"},

      {"closed_form_total_force", "reference", "[S L^2]", "the flat punch's force 2 a E* delta"},
      {"hertz_depth", "reference", "[L]", "the depth Hertz's theory is evaluated at"},
      {"hertz_contact_radius", "reference", "[L]", "Hertz's contact radius"},
      {"hertz_total_force", "reference", "[S L^2]", "Hertz's force"},
      {"hertz_max_pressure", "reference", "[S]", "Hertz's largest pressure"},
      {"error_total_force", "reference", "[-]", "total_force / hertz_total_force - 1"},
      {"error_max_pressure", "reference", "[-]", "max_pressure / hertz_max_pressure - 1"},
      {"error_contact_radius", "reference", "[-]", "contact_radius / hertz_contact_radius - 1"},
      {"cattaneo_mindlin_stick_radius", "reference", "[L]", "c = a (1 - Q/(f P))^(1/3) (plane strain: Cattaneo's strip, a (1 - Q/(f P))^(1/2)); not for 3d rolling, which has no closed form for it"},
      {"carter_creepage", "reference", "[-]", "plane-strain rolling with a creepage (not a turning ball): Carter's xi = -f (a - a') / R for the force found, a' = a (1 - |F_x|/(f P))^(1/2) (doc/rolling.md)"},
      {"closed_form_applies", "reference", "bool", "rolling: whether Kalker's linear theory (Carter's in plane strain) holds for this run: nu = 0.5 (no normal-tangential coupling), and for Kalker's |F_x| <= 0.1 f P; the screen says why not"},
      {"kalker_linear_force_x", "reference", "[S L^2]", "Kalker's linear theory: -G* c^2 C11 xi, with c^2 = contact_area / pi and G* Kalker's combined shear modulus, 2 G for a rigid stamp (doc/rolling.md)"},
      {"kalker_linear_force_y", "reference", "[S L^2]", "Kalker's linear theory: -G* c^2 C22 eta + G* c^3 C23 phi (the spin's sign: doc/conventions.md)"},
      {"kalker_c11", "reference", "[-]", "Kalker's C11 at the scene's nu (the combined nu with an elastic stamp)"},
      {"kalker_c22", "reference", "[-]", "Kalker's C22 at the scene's nu"},
      {"kalker_c23", "reference", "[-]", "Kalker's C23 (spin) at the scene's nu"},

      {"sweep_quantity", "sweep", "text", "Loading/Sweep/Quantity: the entry stepped through"},
      {"sweep_values", "sweep", "count", "the values Loading/Sweep/Values lists"},
      {"sweep_points_solved", "sweep", "count", "the points solved (all, unless one did not converge); the other sections hold the last"},
      {"sweep_table", "sweep", "text", "the table of the points, a row each: sweep.csv"},
      {"sweep_plot", "sweep", "text", "their curve, force over depth or creep force over creepage: sweep.svg"},

      {"setup_seconds", "timings", "[s]", "FEM: mesh, dofs and constraints"},
      {"assembly_seconds", "timings", "[s]", "FEM: matrices and preconditioners"},
      {"solve_seconds", "timings", "[s]", "FEM: all elastic solves"},
      {"first_solve_seconds", "timings", "[s]", "FEM: the first (cold) elastic solve"},
      {"operator_setup_seconds", "timings", "[s]", "half-space: building [B]"},
      {"operator_memory_mb", "timings", "[MB]", "half-space: [B]'s memory"},
      {"seconds_per_application", "timings", "[s]", "one application of the Green's operator"},
      {"contact_solve_seconds", "timings", "[s]", "the contact iteration, setup excluded"},
      {"wall_seconds", "timings", "[s]", "the whole run"},
      {"peak_memory_mb", "timings", "[MB]", "the largest resident memory of rank 0"},
      {"huge_page_mb", "timings", "[MB]", "rank 0's memory on transparent huge pages at the end"},
    };
  } // namespace

  const std::vector<SummarySection> &summary_sections()
  {
    static const std::vector<SummarySection> sections = {
      {"run", "what ran: the program, the scene and the models chosen in it"},
      {"mesh", "the discretisation: half-space grid or finite-element mesh"},
      {"solver", "how the iteration went"},
      {"solution", "the answer, in the conventions of doc/conventions.md (magnitudes positive)"},
      {"reference", "closed forms for the scene, where one applies, and the errors against them"},
      {"sweep", "a sweep's points (Loading/Sweep): how many, and the files that hold them"},
      {"timings", "wall times and memory (these differ from run to run; never compare them as results)"},
    };
    return sections;
  }

  const std::vector<SummaryKey> &summary_schema()
  {
    return schema_table;
  }

  const std::vector<std::pair<std::string, std::string>> &summary_warning_codes()
  {
    static const std::vector<std::pair<std::string, std::string>> codes = {
      {"contact_at_grid_edge", "the contact reaches the edge of the half-space grid: the answer is cut"},
      {"contact_at_surface_edge", "the contact reaches the edge of the FEM candidate surface S_c: the answer is cut (not where the stamp's own face ends first, as at a flat punch's rim)"},
      {"contact_below_resolution", "the stamp presses in, but no surface point is in contact: the contact is smaller than the cells"},
      {"coarse_contact", "the contact covers so few points (a radius under two cells) that its error is large"},
      {"locking_risk", "degree-1 elements near nu = 0.5 lock: the force comes out too high"},
      {"coarse_tolerance", "an absolute tolerance large against the pressure's scale"},
      {"stamp_out_of_reach", "no surface point is within the stamp's reach at this depth: no contact, zero force"},
      {"output_incomplete", "a result file could not be written whole; the message names it"},
    };
    return codes;
  }

  void print_summary_schema(std::ostream &out)
  {
    for (const auto &section : summary_sections())
      {
        out << "### " << section.name << "\n\n" << section.meaning << ".\n\n";
        out << "| key | unit | meaning |\n|---|---|---|\n";
        for (const auto &k : summary_schema())
          if (k.section == section.name)
            out << "| `" << k.key << "` | " << k.unit << " | " << k.meaning << " |\n";
        out << "\n";
      }
    out << "### warnings\n\nA list of objects {\"code\": ..., \"message\": ...}; the codes:\n\n"
        << "| code | meaning |\n|---|---|\n";
    for (const auto &[code, meaning] : summary_warning_codes())
      out << "| `" << code << "` | " << meaning << " |\n";
  }
} // namespace dualcontact
