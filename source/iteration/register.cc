#include <dualcontact/iteration/scheme.h>

// Every iteration scheme, the default first; each file of this folder
// defines its register_<name>.
#define DUALCONTACT_SCHEMES(X, arg) \
  X(first_order, arg)               \
  X(accelerated, arg)               \
  X(conjugate_gradient, arg)        \
  X(anderson, arg)                  \
  X(active_set, arg)                \
  X(semismooth_newton, arg)

namespace dualcontact
{
  DUALCONTACT_DEFINE_REGISTRY(SchemeRegistry, scheme_registry, DUALCONTACT_SCHEMES)
} // namespace dualcontact
