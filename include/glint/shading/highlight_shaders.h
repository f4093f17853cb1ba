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
// for bit and a LESS_EQUAL test against it keeps precisely the visible surface; and the
// projector's texture coordinates of eq. 9, u = 0.5 + 0.5 q.x/q.w, v = 0.5 - 0.5 q.y/q.w with
// q = clip_from_object_projector * x, interpolated perspective-correctly (varyings 0, 1); the
// projector's tint (linear RGB, alpha 1) rides along as flat varyings 2..4.
// The pixel stage samples the highlight texture (bilinear, clamp to a transparent border, so
// outside [0,1]^2 nothing is painted) and multiplies by the tint: premultiplied RGBA.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"

namespace glint::shading {

// What the highlight draw projects with, per projector.
struct HighlightProjection {
  glm::dmat4 clip_from_object;  // the projector's (highlight/projector.h)
  glm::vec3 tint{1.0f};         // linear RGB: colour * light colour * intensity
};

// One entry of the highlight draw's vertex buffer.
struct HighlightVertex {
  int32_t vertex = 0;     // mesh vertex
  int32_t projector = 0;  // index into the projections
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
  glm::dmat4 clip_from_object_;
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
};

}  // namespace glint::shading
