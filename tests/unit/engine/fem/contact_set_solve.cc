// The FEM body's contact-set solve (the active-set step): the held nodes at
// the gap, the others free of traction.
// - After a change of set its matrix, assembled again only at the cells
//   whose lines moved (ElasticSystem::change_constraints, which must take
//   out deal.II's |k_ii| on constrained diagonals by hand), gives what a
//   body assembled under the new set from the start gives.
// - It agrees with the generic solve every body has (conjugate gradients on
//   the compliance's block on the held nodes, SurfaceOperator's own), which
//   reaches the same problem through the other map.
// - Every node held, its pressure is the stiffness map's.
// With hanging nodes on S_c (one local refinement) and without, and with
// the direct solver, whose factorization must follow the moved lines.

#include <deal.II/base/mpi.h>

#include "../../check.h"
#include "block_body.h"

using namespace dualcontact;

namespace
{
  double relative_difference(const Vector<double> &a, const Vector<double> &b)
  {
    Vector<double> d(a);
    d -= b;
    return d.linfty_norm() / std::max(b.linfty_norm(), 1e-300);
  }

  std::unique_ptr<test::BlockBody> make(const unsigned int local_refinements, const std::string &solver)
  {
    return test::block_body({{"Global refinements", "2"},
                             {"Local refinements", std::to_string(local_refinements)},
                             {"Refinement radius", "1.0"},
                             {"Linear solver", solver},
                             {"Linear solver tolerance", "1e-12"}});
  }

  /** The nodes within @p radius of the axis. */
  std::vector<bool> disc(const FemSurfaceOperator<3> &body, const double radius)
  {
    std::vector<bool> held(body.n_points());
    for (unsigned k = 0; k < held.size(); ++k)
      {
        const auto &x = body.surface().points()[k];
        held[k]       = x[0] * x[0] + x[1] * x[1] < radius * radius;
      }
    return held;
  }

  void check(const unsigned int local_refinements, const std::string &solver)
  {
    const auto changed = make(local_refinements, solver), fresh = make(local_refinements, solver);
    FemSurfaceOperator<3> &body = *changed->body;
    const unsigned         n    = body.n_points();
    Vector<double>         gap(n);
    for (unsigned k = 0; k < n; ++k)
      {
        const auto &x = body.surface().points()[k];
        gap[k]        = -0.05 + 0.02 * (x[0] * x[0] + x[1] * x[1]);
      }
    const std::vector<bool> small = disc(body, 0.7), large = disc(body, 1.2);
    SurfaceField            p1, w1, p2, w2, p3, w3;
    // The lines move both ways: nodes held, then freed again (a freed
    // row keeps whatever its constrained diagonal was left with).
    body.solve_with_contact_set(small, gap, p1, w1, 0.);
    body.solve_with_contact_set(large, gap, p1, w1, 0.);
    body.solve_with_contact_set(small, gap, p1, w1, 0.);
    fresh->body->solve_with_contact_set(small, gap, p2, w2, 0.);
    const double moved = relative_difference(p1.values(), p2.values());
    std::cout << solver << ", local refinements " << local_refinements << ": " << n << " nodes, held "
              << std::count(small.begin(), small.end(), true) << " and "
              << std::count(large.begin(), large.end(), true) << "; moved lines against fresh: "
              << moved << std::flush;
    CHECK(moved < 1e-8);
    CHECK(relative_difference(w1.values(), w2.values()) < 1e-8);
    for (unsigned k = 0; k < n; ++k)
      if (small[k])
        CHECK(std::abs(w1(k, 0) - gap[k]) < 1e-12);

    // The generic solve through the compliance, on the fresh body.
    fresh->body->SurfaceOperator::solve_with_contact_set(large, gap, p3, w3, 0.);
    fresh->body->solve_with_contact_set(large, gap, p2, w2, 0.);
    const double generic = relative_difference(p3.values(), p2.values());
    std::cout << "; generic against the elastic solve: " << generic << std::flush;
    CHECK(generic < 1e-6);
    CHECK(relative_difference(w3.values(), w2.values()) < 1e-6);
    double pushed = 0;
    for (unsigned k = 0; k < n; ++k)
      pushed += p2(k, 0) * body.point_areas()[k];
    CHECK(pushed < 0); // compressive on the whole

    // Every node held: the stiffness map's pressure.
    const std::vector<bool> all(n, true);
    SurfaceField            w_field(n, 1), p_stiff(n, 1);
    w_field.values() = gap;
    body.solve_with_contact_set(all, gap, p1, w1, 0.);
    body.stiffness(w_field, p_stiff);
    const double whole = relative_difference(p1.values(), p_stiff.values());
    std::cout << "; all held against the stiffness map: " << whole << std::endl;
    CHECK(whole < 1e-8);
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check(0, "cg-amg");
  check(1, "cg-amg");
  check(1, "direct"); // the factorization made again after a change
  return test::finish();
}
