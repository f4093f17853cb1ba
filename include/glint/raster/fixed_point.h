// glint/raster/fixed_point.h -- every fixed-point and tiling constant of the rasterizer, with
// the overflow bound that each one keeps.
//
// Window positions snap to 16.8 fixed point (kSubpixelBits fractional bits, round to nearest
// even: the Direct3D 11 functional spec, section 3.4.1). Edge functions are evaluated exactly
// in 64-bit integers. The clipper keeps every vertex inside a guard band (guard_band()) so
// that the snapped coordinates, and therefore every edge function, are bounded whatever the
// input: a triangle with vertices at +-1e30 is clipped first and never reaches the integer
// code with a value that could overflow.
//
// The chain of bounds (K = kMaxWindowCoord = 2^14 pixels):
//   clipper        |x_clip| <= G_x w, |y_clip| <= G_y w, 0 <= z <= w, w >= kMinClipW
//   viewport       |x_window|, |y_window| <= K (guard_band() chooses G from the target size)
//   snapping       |X| <= K * 2^8 = 2^22 (+ rounding); clamped to kMaxFixed = 2^23 - 1 anyway,
//                  so even a float rounding slip at the guard plane cannot exceed it
//   edge deltas    |X_b - X_a| <= 2^24
//   edge function  E(p) = dX (Y_p - Y_a) - dY (X_p - X_a): each product <= 2^24 * 2^24 = 2^48,
//                  |E| <= 2^49; the bias of the fill rule adds 1. Stepping one pixel adds
//                  |dY| * 2^8 <= 2^32, and traversal never leaves the triangle's bounding box,
//                  inside which |E| <= 2^49 still holds. 2^49 << 2^63: no overflow, and 14
//                  bits of headroom remain. (2^49 < 2^53 also means E converts to double
//                  exactly; glint converts it to float, relative error 2^-24.)
//   twice the area <= 2^49; the sum of the fan's areas of a clipped polygon (<= 8 triangles)
//                  <= 2^52.
#pragma once

#include <cstdint>

namespace glint::raster {

// 16.8: 8 fractional bits, i.e. 1/256 pixel (Direct3D 11 requires at least 8).
inline constexpr int kSubpixelBits = 8;
inline constexpr int32_t kSubpixelScale = 1 << kSubpixelBits;  // 256
inline constexpr int32_t kSubpixelHalf = kSubpixelScale / 2;   // a pixel centre's offset

// Largest |window coordinate| in pixels that the guard band lets through (see above).
inline constexpr float kMaxWindowCoord = 16384.0f;  // 2^14
// Largest render target side: the guard band must at least contain the viewport (G >= 1).
inline constexpr int kMaxTargetSize = 16384;
// Snapped coordinates are clamped to +-kMaxFixed: a safety net only, the clipper already keeps
// them within +-2^22 + 1.
inline constexpr int32_t kMaxFixed = (1 << 23) - 1;

// The w plane: a vertex with w < kMinClipW is outside (handles w <= 0, the eye plane, and
// z = w = 0, where the near and far planes alone would let a point with w = 0 through).
// 1/kMinClipW = 1e20, and the perspective weights E * (1/w) <= 2^49 * 1e20 ~ 6e34 stay finite
// in float (their sum of three too).
inline constexpr float kMinClipW = 1e-20f;

// Edge values in int32 lanes. The SSE2 span scan and the AVX2 small-box scan
// (src/raster/coverage.cpp) step edge functions in 32-bit lanes where the values allow: every
// value a lane holds must lie in (-kLaneEdgeLimit, kLaneEdgeLimit), and every addend stepped
// onto it (one step, four steps of the span scan, the fill rule's bias) too. A value plus one
// addend then stays inside (-2^31, 2^31): a lane never wraps, so it holds the exact int64
// value, and converts to the same float. Triangles whose values exceed it (|E| reaches 2^49,
// above) take the int64 path; the bound only decides which path, never the result.
inline constexpr int64_t kLaneEdgeLimit = int64_t(1) << 30;

// Tiles: 64 x 64 pixels (llvmpipe's TILE_ORDER 6). One thread renders one tile whole, its
// triangles in submission order. 64 keeps a tile's colour (64 KiB) and depth (16 KiB) in L2.
inline constexpr int kTileOrder = 6;
inline constexpr int kTileSize = 1 << kTileOrder;

// Guard band half-widths in NDC units for a target of width x height pixels: clip-space
// x is kept in [-G_x w, G_x w] and y in [-G_y w, G_y w]. NDC x = +-G maps to window
// x = (1 +- G) width / 2, so G = 2K / width - 1 gives |x_window| <= K. For width <= K this
// is >= 1 (the guard band contains the viewport).
struct GuardBand {
  float x = 1.0f, y = 1.0f;
};
inline GuardBand guard_band(int width, int height) {
  return {2.0f * kMaxWindowCoord / float(width) - 1.0f,
          2.0f * kMaxWindowCoord / float(height) - 1.0f};
}

}  // namespace glint::raster
