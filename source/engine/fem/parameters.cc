#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/engine/fem/parameters.h>

namespace dualcontact
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void FiniteElementParameters::declare(dealii::ParameterHandler &prm)
  {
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
    prm.declare_entry("Refinement radius", "0.6", Double(0),
                      "[L] Radius around the first contact point (the origin) "
                      "refined 'Local refinements' more times.");
    prm.declare_entry("Volumetric strain", "full", dealii::Patterns::Selection("full|mean dilatation"),
                      "full: the lambda div u div v term integrated like the rest; "
                      "mean dilatation: on each cell's mean divergence (B-bar, "
                      "selective reduced integration), which keeps degree-1 "
                      "hexahedra and quadrilaterals from locking as nu -> 0.5 "
                      "(doc/theory.md). On linear tetrahedra the divergence is one "
                      "constant per cell already: it changes nothing there.");
    prm.declare_entry("Linear solver", "cg-amg", linear_solver_choices.pattern(),
                      "cg-amg: conjugate gradients with Trilinos ML algebraic "
                      "multigrid given the rigid-body modes; direct: Amesos "
                      "(KLU) factorization, for small problems.");
    prm.declare_entry("Linear solver tolerance", "1e-10", Double(0, 1),
                      "[-] Residual at which each elastic solve stops, relative "
                      "to the largest right-hand side of the run's evaluations "
                      "(the load's scale) or to its own, whichever is larger: "
                      "a small search direction's image is solved to the same "
                      "absolute accuracy as an iterate (doc/theory.md section 8).");
    prm.declare_entry("Start vectors", "12", Integer(0, 200),
                      "[-] Solutions each elastic system keeps to start the next "
                      "solve from their Galerkin projection (doc/theory.md "
                      "section 8): a vector of the mesh's size each; 0 starts "
                      "every solve from zero.");
    prm.declare_entry("AMG modes", "rigid body", amg_modes_choices.pattern(),
                      "[-] The near null space the AMG of cg-amg is built from: "
                      "'rigid body' (translations and rotations) makes a "
                      "stronger preconditioner; 'translations' one that is "
                      "about twice as cheap to build and half the memory, at "
                      "about 1.3 times the CG iterations. A scheme of few "
                      "solves (active set) gains by translations, one of "
                      "many (conjugate gradients) by rigid body "
                      "(doc/theory.md section 9).");
    prm.declare_entry("Maximum linear iterations", "2000", Integer(1),
                      "[-] Cap on the CG iterations of one solve; reaching it "
                      "stops the run (exit status 5).");
    prm.declare_entry("Contact zone gap", "0.5", Double(0),
                      "[L] The greatest possible contact zone: S_c keeps the "
                      "surface points whose initial gap delta_N is below this; "
                      "the rest of the contact boundary is traction-free and "
                      "takes no part in the iteration.");
    prm.declare_entry("Symmetry", "none", symmetry_choices.pattern(),
                      "Model a half (x1 >= 0) or a quarter (x1, x2 >= 0) of a "
                      "block with symmetry planes (zero normal displacement); "
                      "forces and areas are reported for the whole body.");
    body_shape_registry().declare_parameters(prm);
    prm.leave_subsection();
  }

  void FiniteElementParameters::parse(dealii::ParameterHandler &prm, const std::string &model,
                                      const EntryLocator &locate)
  {
    prm.enter_subsection("Finite element");
    dimension             = prm.get_integer("Dimension");
    degree                = prm.get_integer("Degree");
    mean_dilatation       = prm.get("Volumetric strain") == "mean dilatation";
    global_refinements    = prm.get_integer("Global refinements");
    local_refinements     = prm.get_integer("Local refinements");
    refinement_radius     = prm.get_double("Refinement radius");
    linear_solver         = linear_solver_choices.parse(prm.get("Linear solver"));
    linear_tolerance      = prm.get_double("Linear solver tolerance");
    max_linear_iterations = prm.get_integer("Maximum linear iterations");
    start_vectors         = prm.get_integer("Start vectors");
    amg_modes             = amg_modes_choices.parse(prm.get("AMG modes"));
    contact_zone_gap      = prm.get_double("Contact zone gap");
    symmetry              = symmetry_choices.parse(prm.get("Symmetry"));
    shape                 = body_shape_registry().create(model, prm, locate);
    prm.leave_subsection();

    require(symmetry == Symmetry::none || shape->supports_symmetry_planes(), locate,
            "Body/Finite element/Symmetry", "symmetry planes are available for the block only");
    require(shape->supports_dimension(dimension), locate, "Body/Finite element/Dimension",
            "the " + model + " is a 3d body");
  }
} // namespace dualcontact
