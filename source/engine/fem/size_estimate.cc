#include <dualcontact/base/memory.h>
#include <dualcontact/engine/fem/size_estimate.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;


  template <int dim>
  BodySizeEstimate estimate_body_size(const Triangulation<dim> &coarse, const FiniteElementParameters &fe)
  {
    const bool   simplex  = coarse.all_reference_cells_are_simplex();
    const double children = std::pow(2., dim);
    double       cells    = coarse.n_active_cells() * std::pow(children, fe.global_refinements);
    // Local levels refine the part of the body within the refinement radius
    // of the origin: as a fraction of the body's volume, that of a half ball.
    double volume = 0;
    for (const auto &cell : coarse.active_cell_iterators())
      volume += std::abs(cell->measure());
    const double r      = fe.refinement_radius;
    const double region = dim == 3 ? 2. / 3. * M_PI * r * r * r : 0.5 * M_PI * r * r;
    const double share  = std::min(1., region / std::max(volume, 1e-300));
    cells *= 1 + share * (std::pow(children, fe.local_refinements) - 1);
    // Nodes per cell, and matrix entries per row, of each element.
    const double p             = fe.degree;
    const double nodes_per_cell = simplex ? (dim == 3 ? (p == 1 ? 0.2 : 1.4) : (p == 1 ? 0.5 : 2.)) :
                                            std::pow(p, dim);
    const double row_entries   = simplex ? dim * (dim == 3 ? (p == 1 ? 15. : 60.) : (p == 1 ? 7. : 19.)) :
                                           dim * std::pow(2 * p + 1, dim);
    const double dofs = dim * nodes_per_cell * cells;
    // The matrix (value and column index per entry) 5.5 times over: its
    // sparsity pattern while it is built, Epetra's copy, the AMG hierarchy,
    // the constraints; a few vectors; a kilobyte per cell of mesh. The
    // factor is fitted to measured peaks, on the safe side (doc/gmsh.md).
    const double bytes = dofs * row_entries * 12. * 5.5 + dofs * 8. * 12. + cells * 1024.;
    return {cells, dofs, bytes / 1048576.};
  }

  void check_body_size(const BodySizeEstimate &estimate, const MeshContext &context, MPI_Comm comm)
  {
    // Every rank decides on the same numbers: the least free memory of any.
    const double available =
      megabytes_available_per_rank(comm) * Utilities::MPI::n_mpi_processes(comm);
    std::ostringstream what;
    what.precision(3);
    what << "about " << estimate.cells << " cells, " << estimate.dofs << " dofs and "
         << std::fixed << std::setprecision(0) << estimate.megabytes << " MB";
    if (estimate.megabytes > available)
      throw entry_error(context.locate, "Body/Finite element/Global refinements",
                        "the body would need " + what.str() + ", more than the " +
                          std::to_string(long(available)) +
                          " MB this run may still take (free memory, and ulimit -v per rank): "
                          "use fewer global or local refinements, or a coarser mesh");
    if (estimate.megabytes > 256 && Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << "  fem: building the body, " << what.str() << " (estimated)" << std::endl;
  }

  template BodySizeEstimate estimate_body_size<2>(const Triangulation<2> &, const FiniteElementParameters &);
  template BodySizeEstimate estimate_body_size<3>(const Triangulation<3> &, const FiniteElementParameters &);
} // namespace dualcontact
