#include "vigil/version.h"

namespace vigil {
const char* Version() { return VIGIL_VERSION; }
}  // namespace vigil
