// The block's sides held in the contact plane (Block/Sides = held in plane,
// deal.II step-42's rollers: u1 = u2 = 0, u3 free). Under a uniform
// pressure p on the whole of S_c the block is then in uniaxial strain, and
// the surface sinks uniformly by p H / (lambda + 2 mu), which Q1 and Q2
// represent exactly. With free sides the base's grip makes the sinking
// uneven: the option changes the answer.

#include <deal.II/base/mpi.h>

#include <algorithm>

#include "../../check.h"
#include "block_body.h"

using namespace dualcontact;

namespace
{
  /** The normal displacements of S_c under a uniform pressure 1. */
  Vector<double> sinking(const std::string &sides, const unsigned degree)
  {
    const auto made = test::block_body({{"Global refinements", "2"},
                                        {"Local refinements", "0"},
                                        {"Degree", std::to_string(degree)},
                                        {"Linear solver tolerance", "1e-12"},
                                        {"Block/Width", "1"},
                                        {"Block/Height", "1"},
                                        {"Block/Sides", sides}});
    FemSurfaceOperator<3> &body = *made->body;
    SurfaceField p(body.n_points(), 1), w;
    for (unsigned k = 0; k < body.n_points(); ++k)
      p(k, 0) = -1.; // compressive (doc/conventions.md)
    body.compliance(p, w);
    return w.values();
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double lambda = 2 * 0.3 / (1 - 2 * 0.3), exact = -1. / (lambda + 2); // u_N = -u_3, mu = 1, H = 1
  for (const unsigned degree : {1u, 2u})
    {
      const Vector<double> held = sinking("held in plane", degree);
      double               worst = 0;
      for (const double w : held)
        worst = std::max(worst, std::abs(w - exact));
      std::cout << "Q" << degree << ", sides held in plane: " << held.size()
                << " nodes, largest |u_N - p H / (lambda + 2 mu)| = " << worst << std::endl;
      CHECK(held.size() > 20);
      CHECK(worst < 1e-8);
    }
  const Vector<double> free = sinking("free", 1);
  std::cout << "Q1, free sides: u_N from " << free.linfty_norm() << " to "
            << -*std::max_element(free.begin(), free.end()) << std::endl;
  CHECK(*std::max_element(free.begin(), free.end()) - *std::min_element(free.begin(), free.end()) >
        1e-2 * std::abs(exact));
  return test::finish();
}
