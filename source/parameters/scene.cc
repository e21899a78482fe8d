#include <dualcontact/iteration/scheme.h>
#include <dualcontact/parameters/scene.h>

namespace dualcontact
{
  namespace
  {
    /**
     * @brief What Solver/Scheme = automatic stands for: the scheme that
     * reaches the answer in the least time on this kind of scene
     * (doc/benchmark_newton.md, doc/scaling_counts.md). On rolling, the
     * Newton step's linear solves cost as much as Anderson's whole run.
     */
    std::string fastest_scheme(const bool friction, const bool rolling)
    {
      if (!friction)
        return "active set";
      return rolling ? "anderson" : "semismooth newton";
    }
  } // namespace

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
    material.parse(prm, locate);
    body.parse(prm, locate);
    stamp.parse(prm, locate);
    loading.parse(prm, locate);
    contact.parse(prm);
    solver.parse(prm, locate);
    output.parse(prm);

    const bool friction = contact.law->n_components() > 1;
    if (solver.scheme_is_automatic)
      solver.scheme = fastest_scheme(friction, loading.rolling.rolls());
    // Asked what it can do; the run makes its own.
    const std::unique_ptr<Scheme> scheme = scheme_registry().create(solver.scheme);
    require(!friction || scheme->handles_friction(), locate,
            "Solver/Scheme", "the scheme '" + solver.scheme + "' does not handle friction");
    require(!scheme->needs_preconditioner() ||
              body.engine == Engine::half_space ||
              (contact.algorithm == Algorithm::dual && body.fe.dimension == 3),
            locate, "Solver/Scheme",
            "the scheme '" + solver.scheme +
              "' needs a preconditioner: the half-space has one for either form, a "
              "finite body for the dual form in 3D (use 'conjugate gradient')");
    require(!friction || contact.algorithm == Algorithm::primal, locate, "Contact/Algorithm",
            "the contact law '" + contact.law_name +
              "' needs the primal algorithm (the dual form prescribes the normal "
              "displacement only)");
    require(contact.algorithm == Algorithm::primal ||
              scheme->handles_dual(),
            locate, "Solver/Scheme",
            "the scheme '" + solver.scheme +
              "' steps the primal form only (use Contact/Algorithm = primal, or 'active set' "
              "for the dual form)");
    const bool finite_body = body.engine == Engine::finite_element;
    // A tangential load is odd in the symmetry plane x1 = 0 (and a
    // coupled pressure's tangential traction need not be even in a cut model).
    require(!friction || !finite_body || body.fe.symmetry == Symmetry::none, locate,
            "Body/Finite element/Symmetry",
            "must be none with the contact law '" + contact.law_name +
              "': friction's tangential traction is not symmetric about the planes x1 = 0, x2 = 0");
    require(!friction || !finite_body || body.fe.dimension == 3 || loading.tangential_shift[1] == 0,
            locate, "Loading/Tangential shift x2",
            "must be 0 in plane strain: x2 is out of the plane");
    require(friction || !loading.has_tangential_shift(), locate,
            loading.tangential_shift[0] != 0 ? "Loading/Tangential shift x1" :
                                               "Loading/Tangential shift x2",
            "a tangential shift needs a contact law with friction (Contact/Law = coulomb)");
    const RollingParameters &rolling = loading.rolling;
    require(friction || !rolling.rolls(), locate, "Loading/Rolling/Mode",
            "rolling needs a contact law with friction (Contact/Law = coulomb)");
    require(!rolling.rolls() || !loading.has_tangential_shift(), locate, "Loading/Rolling/Mode",
            "rolling and a tangential shift cannot be combined in one run");
    require(!rolling.rolls() || rolling.method != RollingMethod::direct ||
              scheme->handles_unsymmetric(),
            locate, "Solver/Scheme",
            "the scheme '" + solver.scheme +
              "' needs a symmetric operator; steady rolling solved directly is not "
              "(use 'first order', or Loading/Rolling/Method = march)");
    require(rolling.mode != RollingMode::kinematic || make_stamp(stamp)->hertz_radius() > 0,
            locate, "Loading/Rolling/Mode",
            "kinematic rolling turns a ball: it needs Stamp/Shape = sphere or paraboloid");

    if (finite_body)
      {
        // Q1/Q2 displacement elements lock as nu -> 0.5 (doc/theory.md).
        require(material.poisson_ratio < 0.5, locate, "Material/Poisson ratio",
                "must be < 0.5 for a finite-element body (incompressible "
                "material needs a mixed formulation)");
        require(!material.elastic_stamp(), locate, "Material/Stamp/Model",
                "an elastic stamp needs the half-space engine (Body/Model = half-space): a "
                "finite body meets a rigid stamp");
        require(material.coupled, locate, "Material/Normal-tangential coupling",
                "must be full for a finite-element body: its coupling is its own");
      }
  }
} // namespace dualcontact
