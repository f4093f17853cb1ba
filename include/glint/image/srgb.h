// glint/image/srgb.h -- the sRGB transfer curve (IEC 61966-2-1), the only colour transform
// glint applies.
//
// The proper piecewise curve, not a 2.2 gamma: encode(v) = 12.92 v for v <= 0.0031308, else
// 1.055 v^(1/2.4) - 0.055; decode is its inverse with the break at 0.04045. Computed in
// double so that the 8-bit result does not depend on float rounding of pow.
#pragma once

#include <cstdint>

namespace glint::image {

// linear in [0, 1] -> encoded in [0, 1]. Inputs outside [0, 1] are clamped first.
double srgb_encode(double linear);
// encoded in [0, 1] -> linear in [0, 1]. Inputs outside [0, 1] are clamped first.
double srgb_decode(double encoded);
// linear -> 8-bit code: clamp to [0, 1], encode, round to nearest (halves away from zero).
// NaN maps to 0 (callers reject NaN before: glint never writes one).
uint8_t srgb8_from_linear(float linear);
// Plain 8-bit quantisation of a value in [0, 1] (alpha, display-referred data).
uint8_t unorm8_from_float(float value);

}  // namespace glint::image
