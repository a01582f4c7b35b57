#include "render/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vigil::internal {

Ticks NiceTicks(double low, double high, int target) {
  Ticks ticks;
  if (!(std::isfinite(low) && std::isfinite(high)) || high < low ||
      !std::isfinite(high - low)) {
    return ticks;
  }
  if (high == low) {
    ticks.values = {low};
    return ticks;
  }
  target = std::max(target, 2);
  const double raw = (high - low) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  const double first = std::ceil(low / step - 1e-9);
  const double last = std::floor(high / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) {
    const double v = k * step;
    ticks.values.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  ticks.step = step;
  return ticks;
}

namespace {

// "1.5e7" for 1.5e+07: no plus sign, no leading zeros in the exponent.
std::string Scientific(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*e", decimals, value);
  std::string label = text;
  const size_t e = label.find('e');
  std::string exponent = label.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(exponent.find_first_not_of("+-0"));
  return label.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

}  // namespace

std::string TickLabel(double value, double step) {
  if (!(std::isfinite(value) && std::isfinite(step) && step > 0)) return "?";
  // Steps beyond 1e-4 .. 1e5 (and values beyond 1e9) in scientific
  // notation, with the decimals that tell consecutive ticks apart.
  if (value != 0.0 && (step < 1e-4 || step >= 1e5 || std::abs(value) >= 1e9)) {
    const int digits =
        static_cast<int>(std::floor(std::log10(std::abs(value)))) -
        static_cast<int>(std::floor(std::log10(step) + 1e-9));
    return Scientific(value, std::clamp(digits, 0, 16));
  }
  const int decimals =
      std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  std::string label = text;
  if (label == "-0" || label.rfind("-0.", 0) == 0) {
    // "-0.0" style labels come from rounding tiny negatives.
    bool zero = label.find_first_not_of("-0.") == std::string::npos;
    if (zero) label.erase(0, 1);
  }
  return label;
}

}  // namespace vigil::internal
