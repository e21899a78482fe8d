// The frictionless law alone: one component; its projection leaves an
// admissible normal value alone and clamps the rest to the bound; its
// classification puts the points in contact into the slip set and the rest
// into the separated one. The contact frame is orthonormal and right-handed
// with c first, and a SurfaceField stores components in blocks.

#include <dualcontact/contact/constraint.h>

#include "../check.h"
#include "../halfspace_problem.h"

using namespace dualcontact;

int main()
{
  const ContactLaw &law = test::frictionless();
  CHECK(law.n_components() == 1);

  SurfaceField x(4, 1);
  x(0, 0) = -2, x(1, 0) = 0.5, x(2, 0) = 0.1, x(3, 0) = -0.1;
  Vector<double> bound(4);
  bound[2] = 0.3, bound[3] = -0.2;
  law.project(x, bound);
  CHECK(x(0, 0) == -2);   // inside: unchanged
  CHECK(x(1, 0) == 0);    // outside: to the bound
  CHECK(x(2, 0) == 0.1);  // inside a positive bound
  CHECK(x(3, 0) == -0.2); // outside a negative bound

  SurfaceState state;
  state.traction = x;
  const ContactSets sets = law.classify(state, SurfaceField(), {true, false, false, true});
  CHECK(sets.n_in_contact() == 2);
  CHECK(sets.slip.is_element(0) && sets.slip.is_element(3));
  CHECK(sets.separated.is_element(1) && sets.separated.is_element(2));
  CHECK(sets.stick.n_elements() == 0);
  CHECK(sets.contact_indicator()[3] == 1 && sets.contact_indicator()[1] == 0);

  for (const Tensor<1, 3> c : {Tensor<1, 3>({0., 0., -1.}), Tensor<1, 3>({1., 0., 0.}),
                               Tensor<1, 3>({0.48, -0.6, 0.64})})
    {
      const auto f = contact_frame(c);
      CHECK((f[0] - c).norm() < 1e-15);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
          CHECK(std::abs(f[i] * f[j] - (i == j ? 1. : 0.)) < 1e-14);
      CHECK((cross_product_3d(f[0], f[1]) - f[2]).norm() < 1e-14);
    }

  SurfaceField field(3, 2);
  field(1, 0) = 5, field(2, 1) = 7;
  CHECK(field.values()[1] == 5 && field.values()[3 + 2] == 7);
  CHECK(field.component(1)[2] == 7);
  return test::finish();
}
