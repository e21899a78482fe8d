#include <dualcontact/input_error.h>
#include <dualcontact/parameters.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <cmath>

namespace dualcontact
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    const double max_double = Double::max_double_value;

    /** Throw an InputError for @p entry unless @p ok. */
    void require(const bool ok, const EntryLocator &locate,
                 const std::string &entry, const std::string &problem)
    {
      if (!ok)
        throw InputError(locate(entry) + ": entry '" + entry + "': " + problem);
    }
  } // namespace

  void BodyParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Body");
    prm.declare_entry("Model", "half-space", Selection("half-space|block|cylinder|hemisphere|gmsh"),
                      "The elastic body. half-space: x3 > 0 with its known "
                      "Green's function (Boussinesq-Cerruti) on a square grid. "
                      "The others are meshed with finite elements: block: "
                      "|x1|, |x2| <= width/2, 0 <= x3 <= height, S_c the face "
                      "x3 = 0, fixed at x3 = height (a thin block is a layer "
                      "on a rigid foundation); cylinder: a solid circular "
                      "cylinder on the x3 axis, S_c its end x3 = 0, fixed at "
                      "the other end (3d); hemisphere: a solid half ball "
                      "of radius R with its pole at the origin and its curved "
                      "side, S_c, towards the stamp, fixed on its flat face; "
                      "gmsh: a mesh file with physical tags as boundary ids.");
    prm.enter_subsection("Half-space");
    prm.declare_entry("Grid side length", "1", Double(0, max_double),
                      "[L] Side l of the square that encloses the greatest "
                      "possible contact zone, centred on the stamp axis.");
    prm.declare_entry("Grid cells per side", "16", Integer(2, 4096),
                      "[-] Number M of square cells along each side; the "
                      "pressure is constant on each cell.");
    prm.declare_entry("Influence matrix application", "automatic",
                      Selection("automatic|dense|fft"),
                      "How [B] is applied: dense stores the full matrix "
                      "(test reference, small M only); fft uses its Toeplitz "
                      "structure with zero-padded FFTs; automatic picks dense "
                      "for M <= 8 and fft otherwise (faster from M = 16 on, "
                      "doc/benchmark_halfspace.md).");
    prm.leave_subsection();

    prm.enter_subsection("Finite element");
    prm.declare_entry("Dimension", "3", Integer(2, 3),
                      "[-] 3, or 2 for plane strain (x1 along the surface, "
                      "x2 the depth direction playing x3).");
    prm.declare_entry("Degree", "1", Integer(1, 2), "[-] Degree of the FE_Q elements.");
    prm.declare_entry("Global refinements", "2", Integer(0, 10),
                      "[-] Uniform refinements of the coarse mesh.");
    prm.declare_entry("Local refinements", "2", Integer(0, 10),
                      "[-] Further refinements of the cells within 'Refinement "
                      "radius' of the first contact point, so that the contact "
                      "zone is resolved without refining the whole body.");
    prm.declare_entry("Refinement radius", "0.6", Double(0, max_double),
                      "[L] Radius around the first contact point (the origin) "
                      "refined 'Local refinements' more times.");
    prm.declare_entry("Linear solver", "cg-amg", Selection("cg-amg|direct"),
                      "cg-amg: conjugate gradients with Trilinos ML algebraic "
                      "multigrid given the rigid-body modes; direct: Amesos "
                      "(KLU) factorization, for small problems.");
    prm.declare_entry("Linear solver tolerance", "1e-10", Double(0, 1),
                      "[-] Relative residual at which each elastic solve stops.");
    prm.declare_entry("Maximum linear iterations", "2000", Integer(1),
                      "[-] Cap on the CG iterations of one solve; reaching it "
                      "stops the run (exit status 5).");
    prm.declare_entry("Contact zone gap", "0.5", Double(0, max_double),
                      "[L] The greatest possible contact zone: S_c keeps the "
                      "surface points whose initial gap delta_N is below this; "
                      "the rest of the contact boundary is traction-free and "
                      "takes no part in the iteration.");
    prm.declare_entry("Symmetry", "none", Selection("none|half|quarter"),
                      "Model a half (x1 >= 0) or a quarter (x1, x2 >= 0) of a "
                      "block with symmetry planes (zero normal displacement); "
                      "forces and areas are reported for the whole body.");
    prm.enter_subsection("Block");
    prm.declare_entry("Width", "4", Double(0, max_double), "[L] Side along x1 and x2.");
    prm.declare_entry("Height", "2", Double(0, max_double), "[L] Thickness along x3.");
    prm.leave_subsection();
    prm.enter_subsection("Hemisphere");
    prm.declare_entry("Radius", "1", Double(0, max_double), "[L] Radius of the half ball.");
    prm.leave_subsection();
    prm.enter_subsection("Cylinder");
    prm.declare_entry("Radius", "1.5", Double(0, max_double), "[L] Radius of the cylinder.");
    prm.declare_entry("Length", "2", Double(0, max_double), "[L] Its length along x3.");
    prm.leave_subsection();
    prm.enter_subsection("Gmsh");
    prm.declare_entry("Mesh file", "", Anything(),
                      "A gmsh .msh file (format 2 or 4), relative to the scene "
                      "file's directory unless absolute; physical tags become "
                      "boundary ids.");
    prm.declare_entry("Contact boundary id", "1", Integer(0, 255),
                      "[-] Physical tag of the candidate contact surface S_c.");
    prm.declare_entry("Fixed boundary id", "2", Integer(0, 255),
                      "[-] Physical tag of the fixed surface S_u (u = 0).");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void BodyParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Body");
    model = prm.get("Model");
    prm.enter_subsection("Half-space");
    grid_side             = prm.get_double("Grid side length");
    grid_cells            = prm.get_integer("Grid cells per side");
    influence_application = prm.get("Influence matrix application");
    prm.leave_subsection();
    prm.enter_subsection("Finite element");
    fe.dimension             = prm.get_integer("Dimension");
    fe.degree                = prm.get_integer("Degree");
    fe.global_refinements    = prm.get_integer("Global refinements");
    fe.local_refinements     = prm.get_integer("Local refinements");
    fe.refinement_radius     = prm.get_double("Refinement radius");
    fe.linear_solver         = prm.get("Linear solver");
    fe.linear_tolerance      = prm.get_double("Linear solver tolerance");
    fe.max_linear_iterations = prm.get_integer("Maximum linear iterations");
    fe.contact_zone_gap      = prm.get_double("Contact zone gap");
    fe.symmetry              = prm.get("Symmetry");
    prm.enter_subsection("Block");
    fe.block_width  = prm.get_double("Width");
    fe.block_height = prm.get_double("Height");
    prm.leave_subsection();
    prm.enter_subsection("Hemisphere");
    fe.hemisphere_radius = prm.get_double("Radius");
    prm.leave_subsection();
    prm.enter_subsection("Cylinder");
    fe.cylinder_radius = prm.get_double("Radius");
    fe.cylinder_length = prm.get_double("Length");
    prm.leave_subsection();
    prm.enter_subsection("Gmsh");
    fe.mesh_file           = prm.get("Mesh file");
    fe.contact_boundary_id = prm.get_integer("Contact boundary id");
    fe.fixed_boundary_id   = prm.get_integer("Fixed boundary id");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void MaterialParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("Shear modulus", "1", Double(0, max_double),
                      "[S] Shear modulus G of the body (the paper's mu); > 0.");
    prm.declare_entry("Poisson ratio", "0.3", Double(-1, 0.5),
                      "[-] Poisson ratio nu of the body, in (-1, 0.5].");
    prm.leave_subsection();
  }

  void MaterialParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    shear_modulus = prm.get_double("Shear modulus");
    poisson_ratio = prm.get_double("Poisson ratio");
    prm.leave_subsection();
  }

  void StampParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Stamp");
    prm.declare_entry("Shape", "sphere",
                      Selection("sphere|paraboloid|flat punch|plane|expression"),
                      "The rigid stamp, its lowest point on the axis x = y = 0. "
                      "sphere: a ball of radius R; paraboloid: its Hertz "
                      "approximation r^2/(2R); flat punch: a flat-ended "
                      "cylinder of radius R; plane: a rigid flat x3 = delta "
                      "(to press a curved body onto); expression: the height "
                      "f(x,y) given by 'Profile'.");
    prm.declare_entry("Radius", "1", Double(0, max_double),
                      "[L] R: radius of the sphere or paraboloid, or of the "
                      "flat punch.");
    prm.declare_entry("Profile", "(x^2 + y^2) / (2 * R)", Anything(),
                      "[L] For Shape = expression: height f(x,y) >= 0 of the "
                      "stamp surface above its lowest point, a muparser "
                      "expression in x, y (and the constant R = Radius).");
    prm.leave_subsection();
  }

  void StampParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Stamp");
    shape   = prm.get("Shape");
    radius  = prm.get_double("Radius");
    profile = prm.get("Profile");
    prm.leave_subsection();
  }

  void LoadingParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Loading");
    prm.declare_entry("Mode", "depth", Selection("depth|force"),
                      "depth: prescribe the approach delta of the stamp; "
                      "force: prescribe the total normal force and find delta "
                      "by an outer iteration.");
    prm.declare_entry("Depth", "0.1627", Double(-max_double, max_double),
                      "[L] delta: how far the stamp is pushed into the body "
                      "beyond first touch (Mode = depth; the start of the outer "
                      "iteration for Mode = force). A stamp that does not reach "
                      "the surface (delta <= 0) gives zero contact.");
    prm.declare_entry("Force", "0.25", Double(0, max_double),
                      "[S L^2] Total normal force on the stamp (Mode = force), "
                      "a positive magnitude.");
    prm.declare_entry("Force tolerance", "1e-4", Double(0, 1),
                      "[-] Relative tolerance on the total force (Mode = force).");
    prm.declare_entry("Maximum load steps", "50", Integer(1, 10000),
                      "[-] Cap on the outer iterations on delta (Mode = force).");
    prm.leave_subsection();
  }

  void LoadingParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Loading");
    mode            = prm.get("Mode");
    depth           = prm.get_double("Depth");
    force           = prm.get_double("Force");
    force_tolerance = prm.get_double("Force tolerance");
    max_load_steps  = prm.get_integer("Maximum load steps");
    prm.leave_subsection();
  }

  void ContactParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Algorithm", "primal", Selection("primal|dual"),
                      "primal: iterate on the contact pressure, (1.3) of the "
                      "paper; dual: iterate on the normal displacement, (2.4).");
    prm.declare_entry("Non-penetration condition", "normal gap",
                      Selection("normal gap|linearized"),
                      "The two conditions of (4.1). normal gap: u_N <= delta_N "
                      "along the body normal; linearized: Psi + u . grad Psi >= 0 "
                      "with the whole displacement vector, the pressure acting "
                      "along the stamp normal.");
    prm.leave_subsection();
  }

  void ContactParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    algorithm = prm.get("Algorithm");
    condition = prm.get("Non-penetration condition");
    prm.leave_subsection();
  }

  void SolverParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Solver");
    prm.declare_entry("Step size", "0.9", Double(0, max_double),
                      "[S/L (primal), L/S (dual), or - ] rho, the step of the "
                      "projected iteration; > 0. See 'Step size meaning'.");
    prm.declare_entry("Step size meaning", "fraction of stable limit",
                      Selection("absolute|fraction of stable limit"),
                      "absolute: rho as given; fraction of stable limit: rho = "
                      "(Step size) * 2 / lambda_max, lambda_max of the linear "
                      "operator estimated by power iteration (values above 1 "
                      "diverge).");
    prm.declare_entry("Initial pressure", "1", Double(0, max_double),
                      "[S] Magnitude of the uniform compressive pressure p^0 "
                      "(the paper's p = 1) the primal iteration starts from; "
                      "the dual starts from u_N^0 = min(delta_N, 0).");
    prm.declare_entry("Tolerance", "1e-6", Double(0, max_double),
                      "[S] eps of the stopping rule; > 0. For the local rule a "
                      "pressure; for the global rules a sum of cell pressures, "
                      "as the paper's ||p|| = sum |p|. See 'Tolerance meaning'.");
    prm.declare_entry("Tolerance meaning", "absolute", Selection("absolute|relative"),
                      "absolute: eps as given, in pressure units (the paper's "
                      "rule); relative: eps times the current pressure's own "
                      "scale, max_ij |p| for the local rule and ||p|| for the "
                      "global ones, so that eps does not depend on the units "
                      "of the scene (an absolute eps that is large against the "
                      "pressure stops the run early; the summary warns of it).");
    prm.declare_entry("Stopping rule", "local",
                      Selection("local|global change|global norm change"),
                      "local: max_ij |p^{N+1} - p^N| < eps (the paper's "
                      "choice); global change: ||p^{N+1} - p^N|| < eps; global "
                      "norm change: | ||p^{N+1}|| - ||p^N|| | < eps; "
                      "||.|| = sum over cells of |.|.");
    prm.declare_entry("Maximum iterations", "20000", Integer(1, 100000000),
                      "[-] Cap on the iterations; reaching it is reported as "
                      "not converged.");
    prm.declare_entry("Scheme", "first order", Selection("first order|accelerated"),
                      "first order: the paper's update, the simplest difference "
                      "scheme for p' = P{Phi} (Section 3), stable for rho < "
                      "2/lambda_max; accelerated: a second-order scheme, the "
                      "projected step taken from an extrapolation of the last "
                      "two (Nesterov momentum, restarted when a step goes "
                      "uphill or the steps shrink), stable for rho <= 1/lambda_max. 'fraction of "
                      "stable limit' refers to the chosen scheme's limit.");
    prm.declare_entry("Divergence factor", "1e6", Double(1, max_double),
                      "[-] The run is declared divergent when the change "
                      "max |p^{N+1} - p^N| exceeds this factor times its first "
                      "value, or is not a number.");
    prm.leave_subsection();
  }

  void SolverParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Solver");
    step_size         = prm.get_double("Step size");
    step_size_meaning = prm.get("Step size meaning");
    initial_pressure  = prm.get_double("Initial pressure");
    tolerance         = prm.get_double("Tolerance");
    tolerance_meaning = prm.get("Tolerance meaning");
    stopping_rule     = prm.get("Stopping rule");
    max_iterations    = prm.get_integer("Maximum iterations");
    divergence_factor = prm.get_double("Divergence factor");
    scheme            = prm.get("Scheme");
    prm.leave_subsection();
  }

  void OutputParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Directory", "", Anything(),
                      "Where the results go; empty: output/<scene file name "
                      "without .prm>. The --output option overrides it.");
    prm.declare_entry("Profile iterations", "1, 2, 3, 5, 10, 20",
                      List(Integer(1)),
                      "[-] Iterations N whose profiles along the diameter are "
                      "written besides the final one (Fig. 2 of the paper).");
    prm.declare_entry("Write VTU", "true", Bool(),
                      "Write the surface fields as VTU for ParaView.");
    prm.declare_entry("Print timings", "true", Bool(),
                      "Print wall-clock timings to the screen (off in tests "
                      "whose screen output is compared).");
    prm.leave_subsection();
  }

  void OutputParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    directory = prm.get("Directory");
    profile_iterations.clear();
    for (const auto &s :
         dealii::Utilities::split_string_list(prm.get("Profile iterations")))
      profile_iterations.push_back(dealii::Utilities::string_to_int(s));
    write_vtu     = prm.get_bool("Write VTU");
    print_timings = prm.get_bool("Print timings");
    prm.leave_subsection();
  }

  void SceneParameters::declare(ParameterHandler &prm)
  {
    BodyParameters::declare(prm);
    MaterialParameters::declare(prm);
    StampParameters::declare(prm);
    LoadingParameters::declare(prm);
    ContactParameters::declare(prm);
    SolverParameters::declare(prm);
    OutputParameters::declare(prm);
  }

  void SceneParameters::parse(ParameterHandler &prm, const EntryLocator &locate)
  {
    body.parse(prm);
    material.parse(prm);
    stamp.parse(prm);
    loading.parse(prm);
    contact.parse(prm);
    solver.parse(prm);
    output.parse(prm);

    // Open ends of intervals that Patterns::Double cannot express.
    require(material.shear_modulus > 0, locate, "Material/Shear modulus",
            "must be > 0");
    require(material.poisson_ratio > -1, locate, "Material/Poisson ratio",
            "must be in (-1, 0.5]");
    require(body.grid_side > 0, locate, "Body/Half-space/Grid side length",
            "must be > 0");
    require(stamp.radius > 0, locate, "Stamp/Radius", "must be > 0");
    if (body.model != "half-space")
      {
        // Q1/Q2 displacement elements lock as nu -> 0.5 (REFERENCE.md 5).
        require(material.poisson_ratio < 0.5, locate, "Material/Poisson ratio",
                "must be < 0.5 for a finite-element body (incompressible "
                "material needs a mixed formulation)");
        require(body.fe.block_width > 0 && body.fe.block_height > 0, locate,
                "Body/Finite element/Block/Width", "block sides must be > 0");
        require(body.fe.symmetry == "none" || body.model == "block", locate,
                "Body/Finite element/Symmetry", "symmetry planes are available for the block only");
        require(body.model != "cylinder" || body.fe.dimension == 3, locate,
                "Body/Finite element/Dimension", "the cylinder is a 3d body");
        require(body.model != "gmsh" || body.fe.contact_boundary_id != body.fe.fixed_boundary_id,
                locate, "Body/Finite element/Gmsh/Fixed boundary id",
                "must differ from the contact boundary id");
        require(body.model != "gmsh" || !body.fe.mesh_file.empty(), locate,
                "Body/Finite element/Gmsh/Mesh file", "a gmsh body needs a mesh file");
      }
    require(solver.step_size > 0, locate, "Solver/Step size", "must be > 0");
    require(solver.tolerance > 0, locate, "Solver/Tolerance", "must be > 0");
    require(loading.mode != "force" || loading.force > 0, locate,
            "Loading/Force", "must be > 0 when Mode = force");
    require(loading.mode != "force" || loading.force_tolerance > 0, locate,
            "Loading/Force tolerance", "must be > 0 when Mode = force");

    if (stamp.shape == "expression")
      {
        // Parse once here so a typo is an input error, not a crash later.
        try
          {
            dealii::FunctionParser<2> f(1);
            f.initialize("x,y", stamp.profile, {{"R", stamp.radius}});
            const double v = f.value(dealii::Point<2>(0., 0.));
            require(std::isfinite(v), locate, "Stamp/Profile",
                    "is not finite at x = y = 0");
          }
        catch (const InputError &)
          {
            throw;
          }
        catch (const std::exception &e)
          {
            std::string msg = e.what();
            const auto  pos = msg.find("Parser error");
            throw InputError(locate("Stamp/Profile") +
                             ": entry 'Stamp/Profile': cannot parse '" +
                             stamp.profile + "' as a function of x, y" +
                             (pos == std::string::npos ? "" : " (" + msg.substr(pos, msg.find('\n', pos) - pos) + ")"));
          }
      }
  }
} // namespace dualcontact
