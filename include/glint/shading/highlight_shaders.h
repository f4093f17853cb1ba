// glint/shading/highlight_shaders.h -- the highlight pass's shader pair (method.md §6, §8).
//
// One draw per projector over the triangles the restriction walk kept. The vertex stage
// computes each vertex's clip position exactly as SurfaceVertexShader does (same double
// product, same rounding), so the highlight's depth equals the base pass's bit for bit and a
// LESS_EQUAL test against it keeps precisely the visible surface; and the projector's texture
// coordinates of eq. 9, u = 0.5 + 0.5 q.x/q.w, v = 0.5 - 0.5 q.y/q.w with
// q = clip_from_object_projector * x, interpolated perspective-correctly (varyings 0, 1).
// The pixel stage samples the highlight texture (bilinear, clamp to a transparent border, so
// outside [0,1]^2 nothing is painted) and multiplies by the tint: premultiplied RGBA.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"

namespace glint {

class HighlightVertexShader final : public raster::VertexShader {
 public:
  // vertices: the mesh vertices this draw uses (local index -> mesh vertex);
  // clip_from_object: the camera's, as in the base pass; projector_clip_from_object: the
  // projector's (highlight/projector.h).
  HighlightVertexShader(const TriangleMesh& mesh, const std::vector<int32_t>& vertices,
                        const glm::dmat4& world_from_object, const glm::dmat4& clip_from_world,
                        const glm::dmat4& projector_clip_from_object);
  raster::VaryingLayout varyings() const override;
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip, float* varyings) const override;

 private:
  const TriangleMesh& mesh_;
  const std::vector<int32_t>& vertices_;
  glm::dmat4 clip_from_object_;
  glm::dmat4 projector_;
};

class HighlightPixelShader final : public raster::PixelShader {
 public:
  HighlightPixelShader(const raster::Texture& texture, glm::vec4 tint);
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;

 private:
  const raster::Texture& texture_;
  raster::SamplerState sampler_;
  glm::vec4 tint_;  // premultiplied: (rgb * intensity, intensity) for a white texel
};

}  // namespace glint
