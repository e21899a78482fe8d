#include <dualcontact/engine/fem/body_shape.h>

// Every built-in or imported body shape; each file of this folder defines
// its register_<name>.
#define DUALCONTACT_BODY_SHAPES(X, arg) \
  X(block, arg)                         \
  X(cylinder, arg)                      \
  X(hemisphere, arg)                    \
  X(gmsh, arg)

namespace dualcontact
{
  DUALCONTACT_DEFINE_REGISTRY(BodyShapeRegistry, body_shape_registry, DUALCONTACT_BODY_SHAPES)
} // namespace dualcontact
