#include "glint/image/heat_map.h"

#include <algorithm>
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

// matplotlib's magma (colour_map_magma.inc), display-referred, nearest entry.
constexpr float kMagma[256][3] = {
#include "colour_map_magma.inc"
};

void magma(float t, float (&rgb)[3]) {
  const int i = static_cast<int>(std::floor(t * 255.0f + 0.5f));
  for (int c = 0; c < 3; ++c) rgb[c] = kMagma[i][c];
}

using ColourMap = void (*)(float, float (&)[3]);

ColourMap colour_map(const std::string& name) {
  if (name == "inferno") return inferno;
  if (name == "magma") return magma;
  throw std::invalid_argument("heat map: unknown colour map '" + name +
                              "' (glint draws with inferno or magma)");
}

// A 3 x 5 pixel font, one row of 3 bits a line (bit 2 = left column), for the colour bar's
// labels.
struct Glyph {
  char ch;
  unsigned char rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'e', {0, 7, 7, 4, 7}},
};
constexpr int kGlyphScale = 2, kGlyphAdvance = 4 * kGlyphScale;

const Glyph* glyph(char ch) {
  for (const Glyph& g : kFont)
    if (g.ch == ch) return &g;
  return nullptr;
}

}  // namespace

Image heat_map(const std::vector<float>& values, int width, int height, double scale,
               const std::string& map_name) {
  GLINT_CHECK(width >= 1 && height >= 1);
  GLINT_CHECK(values.size() == static_cast<std::size_t>(width) * height);
  GLINT_CHECK(scale > 0 && std::isfinite(scale));
  const ColourMap lookup = colour_map(map_name);
  Image out(width, height, {"R", "G", "B"});
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i] / scale;
    const float t = std::isnan(v) ? 1.0f : static_cast<float>(v < 0 ? 0 : (v > 1 ? 1 : v));
    float rgb[3];
    lookup(t, rgb);
    for (int c = 0; c < 3; ++c) out.pixels[3 * i + c] = rgb[c];
  }
  return out;
}

Image with_colour_bar(const Image& heat, const std::string& map_name,
                      const std::vector<std::pair<double, std::string>>& ticks) {
  GLINT_CHECK(heat.is_consistent() && heat.width >= 1 && heat.channels.size() == 3);
  const ColourMap lookup = colour_map(map_name);
  // Below the map: a gap, the bar, the ticks, the labels, a margin.
  constexpr int kGap = 4, kBar = 12, kTick = 4, kLabel = 5 * kGlyphScale, kMargin = 4;
  const int w = heat.width, bar_top = heat.height + kGap, tick_top = bar_top + kBar;
  const int label_top = tick_top + kTick + 2;
  Image out(w, label_top + kLabel + kMargin, heat.channels);
  std::copy(heat.pixels.begin(), heat.pixels.end(), out.pixels.begin());
  auto put = [&](int x, int y, float v) {
    if (x < 0 || x >= w || y < 0 || y >= out.height) return;
    for (int c = 0; c < 3; ++c) out.at(x, y, c) = v;
  };
  for (int x = 0; x < w; ++x) {
    float rgb[3];
    lookup(w == 1 ? 0.0f : static_cast<float>(x) / static_cast<float>(w - 1), rgb);
    for (int y = bar_top; y < tick_top; ++y)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb[c];
  }
  int free_from = 0;  // the first column a label may use
  for (const auto& [t, text] : ticks) {
    const int x = static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * (w - 1)));
    for (int y = tick_top; y < tick_top + kTick; ++y) put(x, y, 1.0f);
    const int text_w = static_cast<int>(text.size()) * kGlyphAdvance - kGlyphScale;
    const int left = std::clamp(x - text_w / 2, 0, std::max(0, w - text_w));
    if (left < free_from) continue;
    for (size_t k = 0; k < text.size(); ++k) {
      const Glyph* g = glyph(text[k]);
      if (!g) continue;
      const int gx = left + static_cast<int>(k) * kGlyphAdvance;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g->rows[row] & (4 >> col))
            for (int sy = 0; sy < kGlyphScale; ++sy)
              for (int sx = 0; sx < kGlyphScale; ++sx)
                put(gx + col * kGlyphScale + sx, label_top + row * kGlyphScale + sy, 1.0f);
    }
    free_from = left + text_w + kGlyphAdvance;
  }
  return out;
}

}  // namespace glint::image
