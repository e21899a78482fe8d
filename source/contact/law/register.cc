#include <dualcontact/contact/law/contact_law.h>

// Every contact law; each file of this folder defines its register_<name>.
#define DUALCONTACT_CONTACT_LAWS(X, arg) \
  X(frictionless, arg)                  \
  X(coulomb, arg)                       \
  X(tresca, arg)

namespace dualcontact
{
  DUALCONTACT_DEFINE_REGISTRY(ContactLawRegistry, contact_law_registry, DUALCONTACT_CONTACT_LAWS)
} // namespace dualcontact
