// Small shaders and helpers for the raster tests: clip positions and varyings from arrays,
// pixel shaders that output a constant or the first varyings.
#pragma once

#include <cstring>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "glint/raster/pipeline.h"
#include "glint/raster/renderer.h"

namespace glint::raster::test {

// Passes through clip positions and per-vertex varyings given in arrays.
class ArrayVertexShader : public VertexShader {
 public:
  std::vector<glm::vec4> clip;  // [n]
  std::vector<float> values;    // [n * layout.count]
  VaryingLayout layout;

  VaryingLayout varyings() const override { return layout; }
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* out_clip,
                      float* out_varyings) const override {
    for (int32_t i = begin; i < end; ++i) {
      out_clip[i - begin] = clip[i];
      for (int k = 0; k < layout.count; ++k)
        out_varyings[(i - begin) * layout.count + k] = values[size_t(i) * layout.count + k];
    }
  }
  // Adds a vertex given in window coordinates (pixels, y down) at depth z, w = 1, scaled by
  // `w` (the same window position for any w > 0).
  int add_window(float x, float y, float z, int width, int height, float w = 1.0f,
                 std::vector<float> v = {}) {
    clip.emplace_back((x / float(width) * 2.0f - 1.0f) * w, (1.0f - y / float(height) * 2.0f) * w,
                      z * w, w);
    v.resize(size_t(layout.count), 0.0f);
    values.insert(values.end(), v.begin(), v.end());
    return int(clip.size()) - 1;
  }
};

// Writes a constant colour.
class ConstantPixelShader : public PixelShader {
 public:
  explicit ConstantPixelShader(glm::vec4 c) : color_(c) {}
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) color[i] = color_, keep[i] = 1;
  }

 private:
  glm::vec4 color_;
};

// Writes varyings 0..3 as RGBA (missing ones as 0; alpha 1 when fewer than 4).
class VaryingPixelShader : public PixelShader {
 public:
  explicit VaryingPixelShader(int count) : count_(count) {}
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) {
      glm::vec4 c(0, 0, 0, 1);
      for (int k = 0; k < count_ && k < 4; ++k) c[k] = in.varyings[i * kMaxVaryings + k];
      color[i] = c;
      keep[i] = 1;
    }
  }

 private:
  int count_;
};

inline DrawCall make_call(const VertexShader& vs, const PixelShader& ps,
                          const std::vector<std::array<int32_t, 3>>& tris, int32_t vertex_count) {
  DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = vertex_count;
  call.triangles = tris.data();
  call.triangle_count = int32_t(tris.size());
  return call;
}

// Additive, no culling, no depth: every pixel counts how many times it was drawn.
inline PipelineState counting_state() {
  PipelineState s;
  s.cull = CullMode::kNone;
  s.depth_test = DepthTest::kAlways;
  s.depth_write = false;
  s.blend = BlendMode::kAdd;
  return s;
}

}  // namespace glint::raster::test
