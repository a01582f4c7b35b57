// Colours for figures: a perceptual colour map for the information field
// and a qualitative palette for agents that stays distinct from it.
#ifndef VIGIL_RENDER_COLORMAP_H_
#define VIGIL_RENDER_COLORMAP_H_

#include <string>

namespace vigil::internal {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

// Viridis (perceptually uniform, colour-blind safe) at t in [0, 1]
// (clamped), interpolated linearly between 9 stops of the reference map.
Rgb Viridis(double t);

// The i-th agent colour: saturated warm hues absent from viridis (which
// runs purple-blue-green-yellow), distinct from each other with common
// colour-vision deficiencies; cycles after the palette's 6 colours.
Rgb AgentColor(int i);

// "#rrggbb".
std::string Hex(const Rgb& c);
// Relative luminance (sRGB, 0..1), to pick a contrasting outline.
double Luminance(const Rgb& c);

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_COLORMAP_H_
