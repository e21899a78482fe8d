// The active-set step when its loose solves err. A body whose contact-set
// solves are exact, except that those asked to be loose are then made off
// by half their tolerance, each time in the direction that would move a
// point to the other side (a held point's pressure towards tension, a free
// point's displacement into the stamp): the half-space dual under a sphere,
// a flat punch and an elliptic paraboloid (Hertz's first set is a circle, so
// the steps move the rim). After a loose solve the step moves a point only
// by more than that solve's error, so the error moves no point to the side
// the exact answer of the same set puts it off, the erring run takes no
// more sets than the run whose loose solves are exact, and it ends at the
// same pressure. It can fail: with the rule that moves a point on any sign
// (no margin), the erring run on the sphere at M = 64 moved 16 points
// against the exact answer and took 5 sets against 2.
//
// And once a point moves back to the side it left (the overshoot at the
// rim, or a cycle), every solve after it is to full accuracy: a loose solve
// of the set that follows would only be repeated. Checked on every run
// above, and at least one of them must move a point back, or the check
// would say nothing; it fails under the rule it replaced (full accuracy only
// when a whole set came back), which solved the set after the overshoot
// loosely.

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

namespace
{
  /**
   * The half-space, its contact-set solves all exact, and those asked to
   * be loose then made to err by @p error_fraction of their tolerance. It
   * records the sets it is asked to hold.
   */
  class ErringLooseSolves : public HalfSpaceOperator
  {
  public:
    ErringLooseSolves(const SurfaceGrid &grid, const ContactConstraint &constraint,
                      const double error_fraction)
      : HalfSpaceOperator(grid, SurfacePair{1., 0.3}, constraint, 1, true)
      , error_fraction(error_fraction)
    {}

    void solve_with_contact_set(const std::vector<bool> &held, const Vector<double> &gap,
                                SurfaceField &p, SurfaceField &w,
                                const double relative_tolerance) override
    {
      count_wrong_moves(held, gap);
      note_moves_back(held, relative_tolerance);
      if (sets.empty() || sets.back() != held)
        sets.push_back(held);
      HalfSpaceOperator::solve_with_contact_set(held, gap, p, w, 0.);
      last_held = held, exact_p = p, exact_w = w, last_loose = relative_tolerance > 0;
      if (!last_loose)
        return;
      ++loose_solves;
      const double p_error = error_fraction * relative_tolerance * p.component(0).linfty_norm();
      const double w_error = error_fraction * relative_tolerance * w.component(0).linfty_norm();
      for (unsigned int k = 0; k < n_points(); ++k)
        if (held[k])
          p(k, 0) += p_error; // towards tension: freed if it reads > 0
        else
          w(k, 0) += w_error; // into the stamp: held if it reads > g
    }

    const double                   error_fraction;
    unsigned int                   loose_solves = 0;
    unsigned int                   wrong_moves  = 0; ///< after a loose solve, against its exact answer
    std::vector<std::vector<bool>> sets; ///< the sets held, in turn, a repeat once
    bool                           moved_back = false; ///< a point has gone back to the side it left
    unsigned int                   loose_after_move_back = 0; ///< loose solves asked for after that

  private:
    std::vector<bool> last_held;
    std::vector<bool> moved; ///< the point has changed side before
    SurfaceField      exact_p, exact_w;
    bool              last_loose = false;

    /** Whether @p held moves a point back, and loose solves asked for after one did. */
    void note_moves_back(const std::vector<bool> &held, const double relative_tolerance)
    {
      if (moved.empty())
        moved.assign(held.size(), false);
      else
        for (unsigned int k = 0; k < held.size(); ++k)
          if (held[k] != last_held[k])
            {
              moved_back = moved_back || moved[k];
              moved[k]   = true;
            }
      if (moved_back && relative_tolerance > 0)
        ++loose_after_move_back;
    }

    /**
     * The points the step moved after the last (loose) solve to the side
     * that solve's exact answer puts them off: freed though compressed, or
     * held though clear of the stamp.
     */
    void count_wrong_moves(const std::vector<bool> &held, const Vector<double> &gap)
    {
      if (!last_loose)
        return;
      for (unsigned int k = 0; k < n_points(); ++k)
        if (last_held[k] && !held[k])
          wrong_moves += !(exact_p(k, 0) > 0);
        else if (!last_held[k] && held[k])
          wrong_moves += !(exact_w(k, 0) > gap[k]);
    }
  };

  struct Run
  {
    IterationResult                result;
    Vector<double>                 pressure;
    unsigned int                   loose_solves, wrong_moves;
    std::vector<std::vector<bool>> sets;
    bool                           moved_back;
    unsigned int                   loose_after_move_back;
  };

  /** The active set on the dual of @p stamp pressed 0.05 into an M x M grid, the solves erring by @p error_fraction. */
  Run active_set(const Stamp &stamp, const unsigned int m, const double error_fraction)
  {
    const SurfaceGrid     grid(1.0, m);
    std::vector<Point<2>> points;
    for (unsigned k = 0; k < grid.n_cells(); ++k)
      points.push_back(grid.centre(k));
    const ContactConstraint constraint = make_contact_constraint(points, stamp, 0.05, Condition::normal_gap);
    ErringLooseSolves       body(grid, constraint, error_fraction);
    auto form   = make_formulation(Algorithm::dual, body, test::frictionless(), constraint.gap);
    auto scheme = scheme_registry().create("active set");
    ConvergenceMonitor monitor(test::tight_settings(), scheme->traits.monotone);
    SurfaceField       x;
    form->initial_iterate(1., x);
    const auto r = run_iteration(*form, *scheme, monitor, 0., x,
                                 [](const IterationRecord &, const SurfaceState &) {});
    return {r,          form->state().normal_traction(), body.loose_solves, body.wrong_moves, body.sets,
            body.moved_back, body.loose_after_move_back};
  }
} // namespace

int main()
{
  const std::vector<StampParameters> stamps = {
    {"sphere", 1.}, {"flat punch", 0.3}, test::expression_stamp("x^2 / 0.4 + y^2 / 4")};
  unsigned int runs_moving_back = 0;
  for (const StampParameters &parameters : stamps)
    for (const unsigned int m : {32u, 64u})
      {
        const auto stamp = make_stamp(parameters);
        const Run  exact = active_set(*stamp, m, 0.), erring = active_set(*stamp, m, 0.5);
        Vector<double> diff = erring.pressure;
        diff -= exact.pressure;
        std::cout << parameters.shape << ", M = " << m << ": exact solves " << exact.sets.size()
                  << " sets in " << exact.result.iterations << " iterations, erring loose solves "
                  << erring.sets.size() << " sets in " << erring.result.iterations << " ("
                  << erring.loose_solves << " loose, " << erring.wrong_moves
                  << " points moved against the exact answer), max difference " << diff.linfty_norm()
                  << "; a point moved back: " << exact.moved_back << ", " << erring.moved_back
                  << std::endl;
        CHECK(exact.result.converged && erring.result.converged);
        CHECK(erring.loose_solves > 0);
        CHECK(exact.wrong_moves == 0 && erring.wrong_moves == 0);
        CHECK(erring.sets.size() <= exact.sets.size());
        CHECK(diff.linfty_norm() < 1e-8 * exact.pressure.linfty_norm());
        CHECK(exact.loose_after_move_back == 0 && erring.loose_after_move_back == 0);
        runs_moving_back += exact.moved_back + erring.moved_back;
      }
  CHECK(runs_moving_back > 0);
  return test::finish();
}
