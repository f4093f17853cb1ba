#include "glint/image/srgb.h"

#include <algorithm>
#include <cmath>

namespace glint::image {

namespace {
double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN -> 0
}  // namespace

double srgb_encode(double linear) {
  const double v = clamp01(linear);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  const double v = clamp01(encoded);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

uint8_t srgb8_from_linear(float linear) {
  return static_cast<uint8_t>(std::lround(srgb_encode(linear) * 255.0));
}

uint8_t unorm8_from_float(float value) {
  return static_cast<uint8_t>(std::lround(clamp01(value) * 255.0));
}

}  // namespace glint::image
