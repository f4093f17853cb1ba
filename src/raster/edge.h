// src/raster/edge.h -- edge functions of a set-up triangle in 16.8 fixed point, as binning
// (binning.cpp) and the coverage scans (coverage.cpp) evaluate them. Internal to the raster
// module. Bounds: raster/fixed_point.h.
#pragma once

#include <cstdint>

#include "glint/raster/fixed_point.h"
#include "raster/setup.h"

namespace glint::raster::detail {

// One edge function E(p) = dX (Y_p - Y_a) - dY (X_p - X_a) of the directed edge a -> b, positive
// inside a triangle of positive area2 (window space, y down, i.e. clockwise on screen).
// Direct3D 11 top-left rule for such a triangle: an edge is "top" when it is horizontal and
// runs right (dY == 0, dX > 0: the interior is below it), "left" when it runs up (dY < 0).
// A pixel centre is inside iff E > 0 on every edge, or E == 0 on a top or left edge; in
// integers, iff E - bias >= 0 with bias = 0 on top-left edges and 1 elsewhere. Since the
// shared edge of two triangles is traversed in opposite directions by them, exactly one of
// the two counts it as top-left: a centre on it belongs to exactly one triangle.
struct Edge {
  int64_t value;   // E(p) - bias at the first pixel centre of the walk
  int64_t step_x;  // E(p + (1 pixel, 0)) - E(p) = -dY * 256
  int64_t step_y;  // E(p + (0, 1 pixel)) - E(p) = dX * 256
  int64_t bias;
};

inline Edge make_edge(int32_t ax, int32_t ay, int32_t bx, int32_t by, int64_t px, int64_t py) {
  const int64_t dx = int64_t(bx) - ax, dy = int64_t(by) - ay;
  const bool top_left = dy < 0 || (dy == 0 && dx > 0);
  Edge e;
  e.bias = top_left ? 0 : 1;
  e.value = dx * (py - ay) - dy * (px - ax) - e.bias;
  e.step_x = -dy * kSubpixelScale;
  e.step_y = dx * kSubpixelScale;
  return e;
}

// Edge i of a triangle is opposite vertex i: from vertex i+1 to vertex i+2. Its E at a point
// is then twice the area of the sub-triangle (p, v[i+1], v[i+2]), i.e. area2 * b_i, b_i
// the screen-space barycentric coordinate of vertex i (E_i(v_i) == area2 exactly).
inline Edge triangle_edge(const SetupTriangle& t, int i, int64_t px, int64_t py) {
  const int a = (i + 1) % 3, b = (i + 2) % 3;
  return make_edge(t.X[a], t.Y[a], t.X[b], t.Y[b], px, py);
}

// The 16.8 coordinate of pixel i's centre.
inline int64_t pixel_centre(int32_t i) { return int64_t(i) * kSubpixelScale + kSubpixelHalf; }

}  // namespace glint::raster::detail
