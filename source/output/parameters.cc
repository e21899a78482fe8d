#include <dualcontact/output/parameters.h>

#include <deal.II/base/utilities.h>

namespace dualcontact
{
  void OutputParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Directory", "", dealii::Patterns::Anything(),
                      "Where the results go; empty: output/<scene file name "
                      "without .prm>. The --output option overrides it.");
    prm.declare_entry("Profile iterations", "1, 2, 3, 5, 10, 20",
                      dealii::Patterns::List(dealii::Patterns::Integer(1)),
                      "[-] Iterations N whose profiles along the diameter are "
                      "written besides the final one (Fig. 2 of the paper).");
    prm.declare_entry("Write VTU", "true", dealii::Patterns::Bool(),
                      "Write the fields for ParaView (half-space: the surface grid as "
                      "VTK ImageData, surface.vti; FEM: the body as VTU pieces), with "
                      "fields.pvd to step through them.");
    prm.declare_entry("Field iterations", "", dealii::Patterns::List(dealii::Patterns::Integer(1)),
                      "[-] Iterations N whose VTU fields are written besides the final "
                      "ones (surface_iteration_N.vti or volume_iteration_N.pvtu), all "
                      "listed in fields.pvd by iteration. Empty: the final fields only.");
    prm.declare_entry("Progress interval", "2", dealii::Patterns::Double(0),
                      "[s] While the iteration runs, a line on the screen at most "
                      "this often: the stopping rule's measure against its "
                      "threshold, the points in contact, the time spent and an "
                      "estimate of the time left. 0: every iteration.");
    prm.declare_entry("Checkpoint interval", "60", dealii::Patterns::Double(-1),
                      "[s] While the iteration runs, checkpoint.txt (the surface "
                      "iterate and where on the load path it is) at most this often, "
                      "and at the end of a run stopped by the iteration cap; "
                      "`dualcontact --resume DIR` goes on from it. 0: every "
                      "iteration; -1: never. A converged run removes it.");
    prm.declare_entry("Spectrum steps", "0", dealii::Patterns::Integer(0, 10000),
                      "[-] After the solve, measure the extreme eigenvalues of the "
                      "iteration's linear part (the compliance for the primal, the "
                      "stiffness on S_c for the dual) by this many Lanczos steps, on the "
                      "whole surface and on the points that move at the solution: "
                      "summary.json's lambda_min, lambda_max and condition numbers. Each "
                      "step is one operator application (an elastic solve on a FEM "
                      "body), twice over. 0: not measured.");
    prm.declare_entry("Print timings", "true", dealii::Patterns::Bool(),
                      "Print wall-clock timings to the screen (off in tests "
                      "whose screen output is compared).");
    prm.leave_subsection();
  }

  void OutputParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    directory = prm.get("Directory");
    profile_iterations.clear();
    for (const auto &s : dealii::Utilities::split_string_list(prm.get("Profile iterations")))
      profile_iterations.push_back(dealii::Utilities::string_to_int(s));
    field_iterations.clear();
    for (const auto &s : dealii::Utilities::split_string_list(prm.get("Field iterations")))
      field_iterations.push_back(dealii::Utilities::string_to_int(s));
    write_vtu     = prm.get_bool("Write VTU");
    print_timings = prm.get_bool("Print timings");
    progress_interval = prm.get_double("Progress interval");
    checkpoint_interval = prm.get_double("Checkpoint interval");
    spectrum_steps      = prm.get_integer("Spectrum steps");
    prm.leave_subsection();
  }
} // namespace dualcontact
