// The finite-element body's two surface maps are exact inverses of each
// other (the same lumped surface mass on both sides), with and without
// hanging nodes on S_c, and the compliance is symmetric positive definite
// in the area-weighted inner product.

#include <deal.II/base/mpi.h>

#include "../../check.h"
#include "block_body.h"

using namespace dualcontact;

namespace
{
  void check_inverse(const unsigned local_refinements, const unsigned degree)
  {
    const auto made = test::block_body({{"Global refinements", "2"},
                                        {"Local refinements", std::to_string(local_refinements)},
                                        {"Refinement radius", "0.5"},
                                        {"Degree", std::to_string(degree)},
                                        {"Linear solver tolerance", "1e-12"}});
    FemSurfaceOperator<3> &body = *made->body;
    const unsigned n = body.n_points();
    SurfaceField   p_field(n, 1), w_field, p2_field(n, 1), w2_field;
    Vector<double> &p = p_field.values();
    for (unsigned k = 0; k < n; ++k)
      p[k] = -1. - 0.5 * std::sin(3. * k);
    body.compliance(p_field, w_field);
    body.stiffness(w_field, p2_field);
    const Vector<double> &w = w_field.values();
    Vector<double>        diff = p2_field.values();
    diff -= p;
    std::cout << "local refinements " << local_refinements << ", Q" << degree << ": " << n
              << " contact nodes, |stiffness(compliance(p)) - p| / |p| = "
              << diff.l2_norm() / p.l2_norm() << std::endl;
    CHECK(diff.l2_norm() < 1e-7 * p.l2_norm());

    // Symmetry: <A q, compliance(p)> = <A p, compliance(q)>, positivity.
    SurfaceField    q_field(n, 1);
    Vector<double> &q = q_field.values();
    for (unsigned k = 0; k < n; ++k)
      q[k] = std::cos(2. * k);
    body.compliance(q_field, w2_field);
    const Vector<double> &w2 = w2_field.values();
    double pq = 0, qp = 0, pp = 0;
    for (unsigned k = 0; k < n; ++k)
      {
        const double a = body.point_areas()[k];
        pq += a * q[k] * w[k];
        qp += a * p[k] * w2[k];
        pp += a * p[k] * w[k];
      }
    CHECK(std::abs(pq - qp) < 1e-8 * std::abs(pq));
    CHECK(pp > 0);
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check_inverse(0, 1);
  check_inverse(1, 1);
  check_inverse(0, 2);
  return test::finish();
}
