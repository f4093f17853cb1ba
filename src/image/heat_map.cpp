#include "glint/image/heat_map.h"

#include <cmath>
#include <stdexcept>

#include "glint/core/error.h"

namespace glint::image {

namespace {

// The 17 knots (R, G, B) of the "inferno" colour map: matplotlib's inferno (CC0, by Nathaniel
// Smith and Stefan van der Walt; Debian's python3-matplotlib, _cm_listed.py) at entries
// 0, 16, ..., 240 and 255, sRGB-decoded to linear and written to 6 digits. That is the table
// OpenImageIO 2.4's ImageBufAlgo::color_map("inferno") interpolates, which glint's heat maps
// were drawn with before; its last digit is kept where it rounds differently (knots 9 and 12),
// so the heat maps stay the same to the bit.
constexpr float kInferno[17][3] = {
    {0.000113f, 0.000036f, 0.001073f}, {0.003275f, 0.002178f, 0.017634f},
    {0.015183f, 0.003697f, 0.068760f}, {0.046307f, 0.002834f, 0.130327f},
    {0.095494f, 0.005137f, 0.154432f}, {0.163601f, 0.009920f, 0.156097f},
    {0.253890f, 0.016282f, 0.143715f}, {0.367418f, 0.024893f, 0.119982f},
    {0.500495f, 0.038279f, 0.089117f}, {0.642469f, 0.061553f, 0.057555f},
    {0.776190f, 0.102517f, 0.031141f}, {0.883568f, 0.169990f, 0.012559f},
    {0.951614f, 0.271639f, 0.002704f}, {0.972636f, 0.413571f, 0.005451f},
    {0.943272f, 0.599923f, 0.035112f}, {0.884900f, 0.822282f, 0.140466f},
    {0.973729f, 0.996282f, 0.373522f}};

// Piecewise-linear lookup in float, in OpenImageIO's order of operations (its
// interpolate_linear: segment = floor(t * 16), f = t * 16 - segment, k0 * (1 - f) + k1 * f),
// so the colours are its colours bit for bit. t is in [0, 1].
void inferno(float t, float (&rgb)[3]) {
  constexpr int kSegments = 16;
  const float s = t * kSegments;
  const float whole = std::floor(s);
  const int seg = static_cast<int>(whole);
  const int next = seg + 1 < kSegments ? seg + 1 : kSegments;
  const float f = s - whole;
  for (int c = 0; c < 3; ++c) rgb[c] = kInferno[seg][c] * (1.0f - f) + kInferno[next][c] * f;
}

}  // namespace

Image heat_map(const std::vector<float>& values, int width, int height, double scale,
               const std::string& map_name) {
  GLINT_CHECK(width >= 1 && height >= 1);
  GLINT_CHECK(values.size() == static_cast<std::size_t>(width) * height);
  GLINT_CHECK(scale > 0 && std::isfinite(scale));
  if (map_name != "inferno")
    throw std::invalid_argument("heat map: unknown colour map '" + map_name +
                                "' (glint draws with inferno)");
  Image out(width, height, {"R", "G", "B"});
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i] / scale;
    const float t = std::isnan(v) ? 1.0f : static_cast<float>(v < 0 ? 0 : (v > 1 ? 1 : v));
    float rgb[3];
    inferno(t, rgb);
    for (int c = 0; c < 3; ++c) out.pixels[3 * i + c] = rgb[c];
  }
  return out;
}

}  // namespace glint::image
