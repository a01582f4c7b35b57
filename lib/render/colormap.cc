#include "render/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace vigil::internal {
namespace {

Rgb FromHex(unsigned v) {
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0,
          (v & 0xff) / 255.0};
}

double Linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace

Rgb Viridis(double t) {
  static const std::array<unsigned, 9> kStops = {0x440154, 0x472c7a, 0x3b518b,
                                                 0x2c718e, 0x21908d, 0x27ad81,
                                                 0x5cc863, 0xaadc32, 0xfde725};
  if (!std::isfinite(t)) t = 0.0;
  const double x = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), kStops.size() - 2);
  const double w = x - i;
  const Rgb a = FromHex(kStops[i]), b = FromHex(kStops[i + 1]);
  return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

Rgb AgentColor(int i) {
  // Saturated magenta, orange, brown and reds: hues that viridis (purple,
  // blue, green, yellow) never takes, at CIELAB distance >= 35 from all of
  // it, and pairwise >= 16 apart also as seen with deuteranopia, protanopia
  // or tritanopia (>= 33 among the first three; tests/io/render_test.cc
  // measures both).  No white or black: they match the map's two ends.
  static const std::array<unsigned, 6> kPalette = {
      0xf032e6,  // magenta
      0xe69f00,  // orange (Okabe-Ito)
      0x8b4513,  // brown
      0xd55e00,  // vermillion (Okabe-Ito)
      0xcc79a7,  // reddish purple (Okabe-Ito)
      0xe6194b,  // red
  };
  return FromHex(kPalette[static_cast<size_t>(i) % kPalette.size()]);
}

std::string Hex(const Rgb& c) {
  auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", byte(c.r), byte(c.g),
                byte(c.b));
  return text;
}

double Luminance(const Rgb& c) {
  return 0.2126 * Linear(c.r) + 0.7152 * Linear(c.g) + 0.0722 * Linear(c.b);
}

}  // namespace vigil::internal
