#ifndef VIGIL_VERSION_H_
#define VIGIL_VERSION_H_

namespace vigil {
// The library's version, "major.minor.patch".
const char* Version();
}  // namespace vigil

#endif  // VIGIL_VERSION_H_
