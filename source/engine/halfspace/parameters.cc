#include <dualcontact/engine/halfspace/parameters.h>

namespace dualcontact
{
  void HalfSpaceParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Half-space");
    prm.declare_entry("Grid side length", "1", dealii::Patterns::Double(0),
                      "[L] Side l of the square that encloses the greatest "
                      "possible contact zone, centred on the stamp axis.");
    prm.declare_entry("Grid cells per side", "16", dealii::Patterns::Integer(2, 4096),
                      "[-] Number M of square cells along each side; the "
                      "pressure is constant on each cell.");
    prm.declare_entry("Boundary", "free", dealii::Patterns::Selection("free|periodic"),
                      "free: the grid is a square on the surface of an unbounded "
                      "half-space, no pressure beyond it (the stamp's contact must "
                      "lie inside); periodic: the grid is one period of a surface "
                      "that repeats in x1 and x2 (a rough or wavy surface), the "
                      "pressure repeating with it. Periodic takes the normal "
                      "problem only (no friction) and force control is its natural "
                      "loading: the mean pressure is Force / side^2 "
                      "(doc/halfspace.md).");
    prm.declare_entry("Influence matrix application", "automatic",
                      influence_application_choices.pattern(),
                      "How [B] is applied: dense stores the full matrix "
                      "(test reference, small M only); fft uses its Toeplitz "
                      "structure with zero-padded FFTs; automatic picks dense "
                      "for M <= 8 and fft otherwise (faster from M = 16 on, "
                      "benchmarks/halfspace/README.md).");
    prm.declare_entry("FFT planning", "estimate", dealii::Patterns::Selection("estimate|measure"),
                      "How FFTW makes its transform plans. estimate: from the "
                      "sizes alone, so identical runs give identical results to "
                      "the last bit; measure: by timing candidate plans, about "
                      "1.6 times faster transforms at M = 512 here, whose last "
                      "bits may differ from run to run.");
    prm.declare_entry("FFT threads", "1", dealii::Patterns::Integer(1, 64),
                      "Threads per transform (FFTW's). Every MPI rank holds the "
                      "whole grid, so with a rank per core keep 1; one rank on "
                      "a 2-core machine can give each transform both cores "
                      "(benchmarks/scaling/README.md's preconditioned rows use 2). The last "
                      "bits may differ from 1.");
    prm.leave_subsection();
  }

  void HalfSpaceParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Half-space");
    grid_side  = prm.get_double("Grid side length");
    grid_cells = prm.get_integer("Grid cells per side");
    influence_application =
      influence_application_choices.parse(prm.get("Influence matrix application"));
    fft_planning = prm.get("FFT planning") == "measure" ? FftPlanning::measure : FftPlanning::estimate;
    fft_threads  = prm.get_integer("FFT threads");
    periodic     = prm.get("Boundary") == "periodic";
    prm.leave_subsection();
    require(grid_side > 0, locate, "Body/Half-space/Grid side length", "must be > 0");
  }
} // namespace dualcontact
