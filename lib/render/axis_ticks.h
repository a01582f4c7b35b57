// "Nice" axis ticks: multiples of 1, 2 or 5 times a power of ten.
#ifndef VIGIL_RENDER_AXIS_TICKS_H_
#define VIGIL_RENDER_AXIS_TICKS_H_

#include <string>
#include <vector>

namespace vigil::internal {

// Tick values inside [low, high], about `target` of them (at least 2 when
// the range is not empty), all multiples of the returned step.
struct Ticks {
  std::vector<double> values;
  double step = 1.0;
};
Ticks NiceTicks(double low, double high, int target);

// A tick label with just enough decimals for `step` ("2.5", "10", "0.05"),
// in scientific notation for steps outside 1e-4 .. 1e5 or values of 1e9
// and more ("1.5e7", "2e300", "2.5e-8").
std::string TickLabel(double value, double step);

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_AXIS_TICKS_H_
