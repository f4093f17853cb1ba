// glint/shading/highlight_shaders.h -- the highlight pass's shader pair (docs/method.md §6, §8).
//
// One draw per frame paints every projector (docs/method.md §8's "one pass per projector", in one
// call): its vertex buffer lists, projector by projector, the vertices of that projector's
// kept triangles, and its triangles follow in the same order. A pixel therefore sees the
// projectors in the order one draw per projector would give it (the raster pipeline keeps
// submission order within a draw), and the image is the same bit for bit, without a draw's
// fixed cost per projector.
//
// The vertex stage computes each vertex's clip position exactly as SurfaceVertexShader does
// (same double product, same rounding), so the highlight's depth equals the base pass's bit
// for bit and a LESS_EQUAL test against it keeps precisely the visible surface; and passes on
// the projector's texture coordinates of eq. 9, u = 0.5 + 0.5 q.x/q.w, v = 0.5 - 0.5 q.y/q.w
// with q = clip_from_object_projector * x (highlight::projector_texcoord, rounded to float;
// computed once when the draw is assembled and carried in the vertex buffer), interpolated
// perspective-correctly (varyings 0, 1); the projector's tint (linear RGB, alpha 1) rides along as
// flat varyings 2..4. The pixel stage samples the highlight texture (bilinear, clamp to a
// transparent border, so outside [0,1]^2 nothing is painted) and multiplies by the tint:
// premultiplied RGBA.
//
// HighlightTextureSupport says, conservatively, where the texture can paint: the draw leaves
// out the kept triangles whose (u, v) cannot reach a texel of non-zero alpha (the corners of
// the box outside the highlight's shape, the box's overlap beyond the texture's square): it
// leaves out only fragments that would write nothing, so the image is the same bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"

namespace glint::shading {

// What the highlight draw needs per projector beyond its vertices' (u, v).
struct HighlightProjection {
  glm::vec3 tint{1.0f};  // linear RGB: colour * light colour * intensity
};

// One entry of the highlight draw's vertex buffer.
struct HighlightVertex {
  int32_t vertex = 0;     // mesh vertex
  int32_t projector = 0;  // index into the projections
  glm::vec2 uv{0.0f};     // eq. 9 under that projector (highlight::projector_texcoord), float
};

// Where a texture sampled as the pixel stage samples it (bilinear, transparent border) can
// give a non-zero alpha, as a convex octagon in texel coordinates (x, y) = (u w - 0.5,
// v h - 0.5). A bilinear sample at (x, y) reads the texels floor(x), floor(x) + 1 (the same
// in y); its alpha is a weighted sum of theirs, so it is zero unless one of them has an
// alpha that is not exactly zero (NaN and negative values count as non-zero): texel (i, j)
// can be read only from [i - 1, i + 1) x [j - 1, j + 1). The octagon bounds x, y, x + y and
// x - y over those squares of every such texel, widened by a rounding margin.
//
// A triangle's fragments have (u, v) that are weighted means of its vertices' (weights in
// [0, 1] summing to 1 within a few float ulps, raster/fragment_batch.cpp), so when its three
// vertices lie beyond one side of the octagon, so does every fragment: it cannot paint. Per
// vertex an outcode (one bit per side it lies beyond), per triangle the AND of three.
class HighlightTextureSupport {
 public:
  explicit HighlightTextureSupport(const raster::Texture& texture);
  // Bit 2k: coordinate k below its bound, bit 2k + 1: above; k = x, y, x + y, x - y. A
  // vertex with |x| or |y| above kMaxTexels (where the margin would not cover the rounding)
  // or a non-finite one (the sampler reads NaN as 0) gets 0, as does every vertex for a
  // texture without texels: such a triangle is always drawn.
  uint8_t outcode(glm::vec2 uv) const;
  static bool may_paint(uint8_t a, uint8_t b, uint8_t c) { return (a & b & c) == 0; }
  // Can a triangle whose vertices have texture coordinates uv[0..2] (float, as the vertex
  // stage outputs them) give any fragment a non-zero alpha?
  bool triangle_may_paint(const glm::vec2 uv[3]) const {
    return may_paint(outcode(uv[0]), outcode(uv[1]), outcode(uv[2]));
  }

  // A fragment's coordinate differs from the exact weighted mean of its vertices' by a few
  // float ulps of the largest |x| (about 6e-7 of it, with the sampler's own u w - 0.5), which
  // kMargin texels covers up to kMaxTexels.
  static constexpr double kMaxTexels = 1e5, kMargin = 0.25;

 private:
  bool any_texels_ = false;
  double width_ = 0, height_ = 0;
  double lo_[4] = {}, hi_[4] = {};  // x, y, x + y, x - y: the octagon, margin included
};

class HighlightVertexShader final : public raster::VertexShader {
 public:
  // vertices: the draw's vertex buffer; projections: indexed by HighlightVertex::projector;
  // world_from_object and clip_from_world: the camera's, as in the base pass.
  HighlightVertexShader(const mesh::TriangleMesh& mesh,
                        const std::vector<HighlightVertex>& vertices,
                        const std::vector<HighlightProjection>& projections,
                        const glm::dmat4& world_from_object, const glm::dmat4& clip_from_world);
  raster::VaryingLayout varyings() const override;
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip, float* varyings) const override;

 private:
  const mesh::TriangleMesh& mesh_;
  const std::vector<HighlightVertex>& vertices_;
  const std::vector<HighlightProjection>& projections_;
  glm::dmat4 clip_from_object_;  // the camera's
};

class HighlightPixelShader final : public raster::PixelShader {
 public:
  explicit HighlightPixelShader(const raster::Texture& texture);
  raster::VaryingStorage varying_storage() const override;
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;

 private:
  const raster::Texture& texture_;
  raster::SamplerState sampler_;
  bool gray_ = false;  // raster::is_gray_case: sampled one float a fragment
};

}  // namespace glint::shading
