// Argument checks shared by the built-in constraints' constructors.  They
// throw std::invalid_argument with the constraint kind in the message.
#ifndef VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_
#define VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_

#include <stdexcept>
#include <string>

#include "vigil/constraints.h"

namespace vigil::internal {

// Throws std::invalid_argument unless dimension is 2 or 3: the functors are
// instantiated for those two only.
inline int CheckedDimension(int dimension, const std::string& what) {
  if (dimension != 2 && dimension != 3) {
    throw std::invalid_argument(what + ": dimension " +
                                std::to_string(dimension) +
                                " (must be 2 or 3)");
  }
  return dimension;
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_
