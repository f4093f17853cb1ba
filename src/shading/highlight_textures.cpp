#include "glint/shading/highlight_textures.h"

#include <algorithm>
#include <cmath>

#include "glint/core/error.h"

namespace glint::shading {

namespace {

// Signed distance (in texture units) to a capsule from a to b of radius r, 2D.
double capsule_distance(double x, double y, double ax, double ay, double bx, double by, double r) {
  const double px = x - ax, py = y - ay, dx = bx - ax, dy = by - ay;
  const double t = std::clamp((px * dx + py * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - t * dx, py - t * dy) - r;
}

double shape_distance(BuiltinTexture shape, double u, double v) {
  switch (shape) {
    case BuiltinTexture::kCircle:
      return std::hypot(u - 0.5, v - 0.5) - 0.5;
    case BuiltinTexture::kExclamation: {
      const double bar = capsule_distance(u, v, 0.5, 0.14, 0.5, 0.58, 0.10);
      const double dot = std::hypot(u - 0.5, v - 0.83) - 0.10;
      return std::min(bar, dot);
    }
  }
  return 1.0;
}

}  // namespace

raster::Texture make_builtin_texture(BuiltinTexture shape, int size) {
  GLINT_CHECK(size >= 8);
  raster::Texture t;
  t.width = t.height = size;
  t.gray.resize(size_t(size) * size);  // white: the four channels are the coverage
  const double texel = 1.0 / size;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double d = shape_distance(shape, (x + 0.5) * texel, (y + 0.5) * texel);
      const float coverage = float(std::clamp(0.5 - d / texel, 0.0, 1.0));
      t.gray[size_t(y) * size + x] = coverage;  // premultiplied white
    }
  return t;
}

}  // namespace glint::shading
