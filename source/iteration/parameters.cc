#include <dualcontact/iteration/parameters.h>
#include <dualcontact/iteration/scheme.h>

namespace dualcontact
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  void SolverParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Solver");
    prm.declare_entry("Step size", "0.9", Double(0),
                      "[S/L (primal), L/S (dual), or - ] rho, the step of the "
                      "projected iteration; > 0. See 'Step size meaning'.");
    prm.declare_entry("Step size meaning", "fraction of stable limit",
                      step_meaning_choices.pattern(),
                      "absolute: rho as given; fraction of stable limit: rho = "
                      "(Step size) times the scheme's stable limit, a fixed "
                      "fraction of 2 / lambda_max with lambda_max of the linear "
                      "operator estimated by power iteration (values above 1 "
                      "diverge).");
    prm.declare_entry("Initial pressure", "1", Double(0),
                      "[S] Magnitude of the uniform compressive pressure p^0 "
                      "(the paper's p = 1) the primal iteration starts from; "
                      "the dual starts from u_N^0 = min(delta_N, 0).");
    prm.declare_entry("Tolerance", "1e-6", Double(0),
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
    prm.declare_entry("Stopping rule", "local", stopping_rule_choices.pattern(),
                      "local: max_ij |p^{N+1} - p^N| < eps (the paper's "
                      "choice); global change: ||p^{N+1} - p^N|| < eps; global "
                      "norm change: | ||p^{N+1}|| - ||p^N|| | < eps; "
                      "||.|| = sum over cells of |.|.");
    prm.declare_entry("Maximum iterations", "20000", Integer(1, 100000000),
                      "[-] Cap on the iterations; reaching it is reported as "
                      "not converged.");
    const auto &schemes = scheme_registry();
    prm.declare_entry("Scheme", "automatic", Selection("automatic|" + schemes.selection()),
                      "The difference scheme for p' = P{Phi} (Section 3). automatic: the "
                      "fastest that applies to the scene (without friction: preconditioned "
                      "conjugate gradient on the half-space, active set on a finite body; "
                      "semismooth newton for friction at rest, anderson for rolling); " +
                        schemes.documentation() +
                        ". 'fraction of stable limit' refers to the chosen "
                        "scheme's limit.");
    prm.declare_entry("Nested start", "auto", nested_start_choices.pattern(),
                      "The active-set scheme on a finite body at a prescribed depth: "
                      "on: start from the contact area the same scene has on the "
                      "mesh with one global refinement fewer, solved first and "
                      "itself started so, down to the coarse mesh (full-multigrid "
                      "style; each level costs a fraction of the next); off: from "
                      "Hertz's estimate, where the stamp overlaps the body by half "
                      "its deepest overlap; auto: on in plane strain, where no "
                      "local rule gives the contact width (it depends on the body's "
                      "size), off in 3D, where Hertz's is as good and the count is "
                      "the rim's (doc/theory.md section 9). No effect with other "
                      "schemes, on the half-space or under force control.");
    prm.declare_entry("Divergence factor", "1e6", Double(0),
                      "[-] Growth check: the run is declared divergent when the "
                      "change max |p^{N+1} - p^N| exceeds this factor (>= 1) "
                      "times its first value; 0 turns the check off. A change "
                      "that is not a number always stops the run.");
    prm.declare_entry("Oscillation window", "25", Integer(0),
                      "[-] Oscillation check: too large a step can trap the "
                      "projection in a cycle whose change never falls. A "
                      "monotone scheme (first order) is declared divergent when "
                      "its change stays at or above its first value for this "
                      "many iterations, or does not fall at all over this many "
                      "(a cycle); a scheme with momentum or secants (or "
                      "any scheme on steady rolling solved directly), whose "
                      "change rises and falls while it converges, when the "
                      "geometric mean change of each block of this many "
                      "iterations has set no new low for four blocks and for "
                      "the latter half of the run. 0 turns the check off.");
    prm.leave_subsection();
  }

  void SolverParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Solver");
    step_size                  = prm.get_double("Step size");
    step_meaning               = step_meaning_choices.parse(prm.get("Step size meaning"));
    initial_pressure           = prm.get_double("Initial pressure");
    monitor.tolerance          = prm.get_double("Tolerance");
    monitor.relative_tolerance = prm.get("Tolerance meaning") == "relative";
    monitor.stopping_rule      = stopping_rule_choices.parse(prm.get("Stopping rule"));
    monitor.max_iterations     = prm.get_integer("Maximum iterations");
    monitor.divergence_factor  = prm.get_double("Divergence factor");
    monitor.oscillation_window = prm.get_integer("Oscillation window");
    scheme                     = prm.get("Scheme");
    scheme_is_automatic        = scheme == "automatic";
    nested_start               = nested_start_choices.parse(prm.get("Nested start"));
    prm.leave_subsection();

    require(step_size > 0, locate, "Solver/Step size", "must be > 0");
    // The stopping rule measures the change of one step, which is the step
    // times the residual: a tiny step stops on the initial guess.
    require(step_meaning != StepMeaning::fraction_of_stable_limit || step_size >= 1e-3, locate,
            "Solver/Step size",
            "must be at least 0.001 (of the stable limit): a smaller step changes the iterate "
            "by less than the tolerance before it has moved, so the run would stop on its "
            "initial guess");
    require(monitor.tolerance > 0, locate, "Solver/Tolerance", "must be > 0");
    require(monitor.divergence_factor == 0 || monitor.divergence_factor >= 1, locate,
            "Solver/Divergence factor", "must be >= 1, or 0 to turn the check off");
  }
} // namespace dualcontact
