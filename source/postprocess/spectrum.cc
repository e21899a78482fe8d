#include <dualcontact/iteration/spectrum.h>
#include <dualcontact/postprocess/postprocessor.h>

#include <algorithm>
#include <iostream>

namespace dualcontact
{
  namespace
  {
    /**
     * Section 3's stability and round-off are matters of the spectrum of the
     * iteration's linear part: measured on request (Output/Spectrum steps),
     * by Lanczos, on the whole surface and on the points that still move
     * at the solution. Those are the points in contact for the primal
     * form, whose pressure is free there, and the points out of contact
     * for the dual one, whose displacement is free there; near the
     * solution the step acts on them alone.
     */
    class SpectrumReport : public Postprocessor
    {
    public:
      /** The keys it writes: its part of summary.json's schema. */
      std::vector<SummaryKey> keys() const override
      {
        return {
          {"spectrum_steps", "solver", "count", "Lanczos steps the spectrum measure took (at most Output/Spectrum steps; fewer when it found an invariant subspace, and then exact)"},
          {"lambda_min", "solver", "[L/S] or [S/L]", "the smallest eigenvalue of the iteration's linear part on the whole surface: compliance [L/S] primal, stiffness [S/L] dual"},
          {"lambda_max", "solver", "[L/S] or [S/L]", "its largest eigenvalue there; 2 / lambda_max bounds the first-order step"},
          {"condition_number", "solver", "[-]", "lambda_max / lambda_min (Lanczos: a lower bound)"},
          {"moving_points", "solver", "count", "points that move at the solution: in contact (primal), out of contact (dual)"},
          {"moving_lambda_min", "solver", "[L/S] or [S/L]", "the smallest eigenvalue of the linear part restricted to the moving points"},
          {"moving_lambda_max", "solver", "[L/S] or [S/L]", "the largest one there: the step's stability near the solution"},
          {"moving_condition_number", "solver", "[-]", "their ratio: how much round-off in the data can grow in the answer"},
        };
      }

      std::vector<std::string> execute(const RunContext &context, Summary &summary) override
      {
        const unsigned int steps = context.scene.output.spectrum_steps;
        if (steps == 0)
          return {};
        // A form of its own, so the solve's state is left as it was; the
        // operator applications it costs come after run_info counted them.
        const auto form = make_formulation(context.scene.contact.algorithm, context.engine.body(),
                                           *context.scene.contact.law, context.constraint.gap);
        const bool primal = context.scene.contact.algorithm == Algorithm::primal;
        const unsigned int n = form->n_points();
        std::vector<bool>  everywhere(n, true), moving(n);
        unsigned int       n_moving = 0;
        if (context.state.traction.n_points() == n)
          for (unsigned int k = 0; k < n; ++k)
            n_moving += (moving[k] = context.state.sets.in_contact(k) == primal);
        // Up to 2 x steps operator applications (elastic solves on a FEM
        // body): say so before a silent stretch of minutes.
        if (context.root)
          std::cout << "  measuring the spectrum: up to " << steps
                    << " Lanczos steps on all points, then as many on the moving ones" << std::endl;
        const Vector<double>    &areas = context.engine.body().point_areas();
        const ExtremeEigenvalues whole = extreme_eigenvalues(*form, everywhere, areas, steps);
        const ExtremeEigenvalues moved = extreme_eigenvalues(*form, moving, areas, steps);
        summary.add("spectrum_steps", long(std::max(whole.steps, moved.steps)));
        summary.add("lambda_min", whole.lambda_min);
        summary.add("lambda_max", whole.lambda_max);
        summary.add("condition_number", whole.condition_number());
        summary.add("moving_points", long(n_moving));
        summary.add("moving_lambda_min", moved.lambda_min);
        summary.add("moving_lambda_max", moved.lambda_max);
        summary.add("moving_condition_number", moved.condition_number());
        const std::string unit = primal ? " [L/S]" : " [S/L]";
        return {"spectrum of the " + std::string(primal ? "compliance" : "stiffness") + unit + " (" +
                  std::to_string(whole.steps) + " Lanczos steps): [" + format_number(whole.lambda_min, 4) +
                  ", " + format_number(whole.lambda_max, 4) + "] on all " + std::to_string(n) +
                  " points, condition " + format_number(whole.condition_number(), 4),
                "  on the " + std::to_string(n_moving) + " points " +
                  (primal ? "in contact" : "out of contact") + " (they move at the solution): [" +
                  format_number(moved.lambda_min, 4) + ", " + format_number(moved.lambda_max, 4) +
                  "], condition " + format_number(moved.condition_number(), 4)};
      }
    };
  } // namespace

  std::unique_ptr<Postprocessor> make_spectrum()
  {
    return std::make_unique<SpectrumReport>();
  }
} // namespace dualcontact
