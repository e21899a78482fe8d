#include <dualcontact/stamp/stamp.h>

// Every stamp shape, in the order the documentation lists them; each file of
// this folder defines its register_<name>.
#define DUALCONTACT_STAMPS(X, arg) \
  X(sphere, arg)                   \
  X(paraboloid, arg)               \
  X(flat_punch, arg)               \
  X(plane, arg)                    \
  X(expression, arg)               \
  X(height_map, arg)               \
  X(random_surface, arg)

namespace dualcontact
{
  DUALCONTACT_DEFINE_REGISTRY(StampRegistry, stamp_registry, DUALCONTACT_STAMPS)
} // namespace dualcontact
