#include <dualcontact/iteration/scheme.h>
#include <dualcontact/parameters/scene.h>

namespace dualcontact
{
  namespace
  {
    /**
     * @brief What Solver/Scheme = automatic stands for: the scheme that
     * reaches the answer in the least time on this kind of scene
     * (benchmarks/newton/README.md, benchmarks/scaling/counts.md,
     * benchmarks/halfspace_scale/README.md). On rolling, the Newton step's
     * linear solves cost as much as Anderson's whole run. On the half-space
     * each active set is itself solved by conjugate gradients, so the
     * preconditioned conjugate gradients, which move the set as they go,
     * need fewer applications of [B] (a fifth of them at M = 1024).
     */
    std::string fastest_scheme(const bool friction, const bool rolling, const Engine engine)
    {
      if (!friction)
        return engine == Engine::half_space ? "preconditioned conjugate gradient" : "active set";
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

  namespace
  {
    /** What the scheme the scene runs can and cannot take. */
    void check_scheme(const SceneParameters &scene, const EntryLocator &locate)
    {
      const SchemeTraits &scheme   = scheme_registry().traits(scene.solver.scheme);
      const std::string   name     = "the scheme '" + scene.solver.scheme + "'";
      const bool          friction = scene.contact.law->n_components() > 1;
      require(!friction || scheme.handles_friction, locate, "Solver/Scheme", name + " does not handle friction");
      require(!scheme.needs_preconditioner || scene.body.engine == Engine::half_space ||
                (scene.contact.algorithm == Algorithm::dual && scene.body.fe.dimension == 3),
              locate, "Solver/Scheme",
              name + " needs a preconditioner: the half-space has one for either form, a "
                     "finite body for the dual form in 3D (use 'conjugate gradient')");
      require(scene.contact.algorithm == Algorithm::primal || scheme.handles_dual, locate, "Solver/Scheme",
              name + " steps the primal form only (use Contact/Algorithm = primal, or 'active set' "
                     "for the dual form)");
      const RollingParameters &rolling = scene.loading.rolling;
      require(!rolling.rolls() || rolling.method != RollingMethod::direct || scheme.handles_unsymmetric,
              locate, "Solver/Scheme",
              name + " needs a symmetric operator; steady rolling solved directly is not "
                     "(use 'first order', or Loading/Rolling/Method = march)");
    }

    /** What a friction law, a tangential load and rolling need of the rest. */
    void check_friction(const SceneParameters &scene, const EntryLocator &locate)
    {
      const ContactParameters &contact  = scene.contact;
      const LoadingParameters &loading  = scene.loading;
      const bool               friction = contact.law->n_components() > 1;
      require(!friction || contact.algorithm == Algorithm::primal, locate, "Contact/Algorithm",
              "the contact law '" + contact.law_name +
                "' needs the primal algorithm (the dual form prescribes the normal "
                "displacement only)");
      // A bound that stays g as the pressure falls to zero jumps there; where
      // the tangential traction moves the pressure, the edge points cycle.
      require(contact.law->friction_bound().constant == 0 || !scene.material.couples(), locate, "Contact/Law",
              "the contact law '" + contact.law_name +
                "' bounds the tangential traction by a constant, which jumps to zero where a "
                "point leaves contact: it needs the normal problem uncoupled from the "
                "tangential one (a rigid stamp on the half-space at Material/Poisson ratio = "
                "0.5, or Material/Normal-tangential coupling = none)");
      const bool finite_body = scene.body.engine == Engine::finite_element;
      // A tangential load is odd in the symmetry plane x1 = 0 (and a
      // coupled pressure's tangential traction need not be even in a cut model).
      require(!friction || !finite_body || scene.body.fe.symmetry == Symmetry::none, locate,
              "Body/Finite element/Symmetry",
              "must be none with the contact law '" + contact.law_name +
                "': friction's tangential traction is not symmetric about the planes x1 = 0, x2 = 0");
      require(!friction || !finite_body || scene.body.fe.dimension == 3 || loading.tangential_shift[1] == 0,
              locate, "Loading/Tangential shift x2", "must be 0 in plane strain: x2 is out of the plane");
      require(friction || !loading.has_tangential_shift(), locate,
              loading.tangential_shift[0] != 0 ? "Loading/Tangential shift x1" : "Loading/Tangential shift x2",
              "a tangential shift needs a contact law with friction (Contact/Law = coulomb or tresca)");
      const RollingParameters &rolling = loading.rolling;
      require(friction || !rolling.rolls(), locate, "Loading/Rolling/Mode",
              "rolling needs a contact law with friction (Contact/Law = coulomb or tresca)");
      require(!rolling.rolls() || !loading.has_tangential_shift(), locate, "Loading/Rolling/Mode",
              "rolling and a tangential shift cannot be combined in one run");
      require(rolling.mode != RollingMode::kinematic || make_stamp(scene.stamp)->hertz_radius() > 0, locate,
              "Loading/Rolling/Mode", "kinematic rolling turns a ball: it needs Stamp/Shape = sphere or paraboloid");
    }

    /** What a finite-element body cannot take. */
    void check_finite_body(const SceneParameters &scene, const EntryLocator &locate)
    {
      if (scene.body.engine != Engine::finite_element)
        return;
      const MaterialParameters &material = scene.material;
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

    /**
     * What a periodic half-space takes: the normal block of [B] alone (its
     * tangential blocks are not built), so no friction and the normal-gap
     * condition, whose directions are the grid's -e3.
     */
    void check_periodic(const SceneParameters &scene, const EntryLocator &locate)
    {
      const bool periodic = scene.body.engine == Engine::half_space && scene.body.half_space.periodic;
      // Elsewhere the mean gap depends on how far the grid or S_c reaches.
      require(periodic || scene.loading.mode != LoadingMode::mean_gap, locate, "Loading/Mode",
              "mean gap needs a periodic half-space (Body/Model = half-space, Body/Half-space/Boundary "
              "= periodic): elsewhere the mean gap depends on how far the surface reaches");
      if (!periodic)
        return;
      require(scene.contact.law->n_components() == 1, locate, "Body/Half-space/Boundary",
              "periodic takes frictionless contact only (the contact law '" + scene.contact.law_name +
                "' needs the tangential blocks of [B], which the periodic half-space does not have); "
                "use Contact/Law = frictionless or Boundary = free");
      require(scene.contact.condition == Condition::normal_gap, locate, "Body/Half-space/Boundary",
              "periodic takes Contact/Condition = normal gap only (the linearized condition's "
              "directions need the tangential blocks of [B])");
    }
  } // namespace

  void SceneParameters::parse(ParameterHandler &prm, const EntryLocator &locate)
  {
    material.parse(prm, locate);
    body.parse(prm, locate);
    stamp.parse(prm, locate);
    loading.parse(prm, locate);
    contact.parse(prm);
    solver.parse(prm, locate);
    output.parse(prm);

    if (solver.scheme_is_automatic)
      solver.scheme = fastest_scheme(contact.law->n_components() > 1, loading.rolling.rolls(), body.engine);
    check_friction(*this, locate);
    check_scheme(*this, locate);
    check_finite_body(*this, locate);
    check_periodic(*this, locate);
  }
} // namespace dualcontact
