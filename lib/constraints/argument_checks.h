// Argument checks shared by the built-in constraints' constructors.  They
// throw std::invalid_argument with the constraint kind in the message.
#ifndef VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_
#define VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_

#include <cmath>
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

// Throws unless value is finite and >= minimum (> minimum when strict).
inline double CheckedValue(double value, double minimum, bool strict,
                           const std::string& what) {
  const bool ok =
      std::isfinite(value) && (strict ? value > minimum : value >= minimum);
  if (!ok) {
    throw std::invalid_argument(what + " must be finite and " +
                                (strict ? "> " : ">= ") +
                                std::to_string(minimum));
  }
  return value;
}

inline StepWindow CheckedWindow(StepWindow window, const std::string& what) {
  if (window.first < 0 || window.first > window.last) {
    throw std::invalid_argument(
        what + ": window [" + std::to_string(window.first) + ", " +
        std::to_string(window.last) + "] needs 0 <= first <= last");
  }
  return window;
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_ARGUMENT_CHECKS_H_
