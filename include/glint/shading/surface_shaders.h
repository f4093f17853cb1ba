// glint/shading/surface_shaders.h -- the base-pass shader pairs on the raster pipeline:
// per-pixel Blinn-Phong, Gouraud (per-vertex Blinn-Phong), cartoon shading, and the AOV
// shaders (world normal, thresholded specular mask).
//
// Conventions
//  - Vertex data come straight from the TriangleMesh (object space, double). The vertex stage
//    transforms in double and hands float varyings on, as a GPU's float pipeline would after
//    a double-precision set-up on the host: clip = clip_from_world * world_from_object * p.
//  - Surface varyings (SurfaceVertexShader, SurfaceVaryings::kPositionAndNormal): 0..2 world
//    position, 3..5 world normal (not normalised after interpolation; the pixel shaders
//    normalise), perspective-correct. SurfaceVaryings::kNormal: 0..2 the same world normal
//    alone, for a Phong pass that never reads the position (phong_reads_position); each
//    varying is interpolated on its own, so the normal gets the same bits in either layout.
//  - Gouraud varyings: 0..2 linear RGB colour, perspective-correct.
//  - Normals transform with the inverse transpose of world_from_object's upper 3x3.
//  - Pixel shaders write linear RGB with alpha 1 and never discard.
#pragma once

#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"
#include "glint/shading/blinn_phong.h"
#include "glint/shading/material.h"

namespace glint::shading {

// Everything the base shaders read besides the vertex data. Built once per frame.
struct SurfaceUniforms {
  glm::dmat4 world_from_object{1.0};
  glm::dmat4 clip_from_world{1.0};
  Material material;
  std::vector<ShaderLight> lights;  // world space
  ViewPoint view;
  // The vertex stage's build (SurfaceVertexShader): kAvx2 runs four vertices a time, with the
  // same bits (each lane the scalar loop's double operations, in its order).
  VectorIsa isa = VectorIsa::kBaseline;
};

std::vector<ShaderLight> to_shader_lights(const std::vector<Light>& lights);

// Which varyings SurfaceVertexShader hands on (the header's conventions).
enum class SurfaceVaryings : uint8_t { kPositionAndNormal, kNormal };

// Whether blinn_phong reads the world position p under these uniforms: for a point light's L,
// or for V when there is a specular term and the view is perspective. Where it does not, a
// Phong pass may draw with SurfaceVaryings::kNormal (3 varyings interpolated, not 6).
bool phong_reads_position(const SurfaceUniforms& uniforms);

class SurfaceVertexShader final : public raster::VertexShader {
 public:
  SurfaceVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& uniforms,
                      SurfaceVaryings layout = SurfaceVaryings::kPositionAndNormal);
  raster::VaryingLayout varyings() const override;
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip, float* varyings) const override;

 private:
  const mesh::TriangleMesh& mesh_;
  glm::dmat4 clip_from_object_;
  glm::dmat4 world_from_object_;
  glm::dmat3 normal_from_object_;
  VectorIsa isa_;
  SurfaceVaryings layout_;
};

class GouraudVertexShader final : public raster::VertexShader {
 public:
  GouraudVertexShader(const mesh::TriangleMesh& mesh, const SurfaceUniforms& uniforms);
  raster::VaryingLayout varyings() const override;
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip, float* varyings) const override;

 private:
  SurfaceVertexShader surface_;
  const SurfaceUniforms& uniforms_;
};

// GLINT_BASE_PASS_DOUBLE: a compile definition for the precision study alone (tests/stability
// builds src/shading/phong_pixel_shader.cpp a second time with it). PhongPixelShader then does
// its per-fragment arithmetic in double (blinn_phong_in<double>) and is declared in the inline
// namespace base_pass_double, so that both variants link into one test program side by side.
// The library and glint never define it.
#if defined(GLINT_BASE_PASS_DOUBLE)
inline namespace base_pass_double {
#endif
// Per-pixel blinn_phong. On x86-64 it shades four fragments at once from the SoA varyings
// (SSE2: the same IEEE operations, in the same order, lane by lane, and the same std::pow
// call per lit fragment, skipped where k_s = 0 makes its product exactly k_s), so its output
// is bit-identical to blinn_phong's (tests/shading/phong_soa_test.cpp).
// `layout` names the vertex shader's varyings (SurfaceVaryings); kNormal needs
// !phong_reads_position(uniforms) (else std::invalid_argument).
class PhongPixelShader final : public raster::PixelShader {
 public:
  explicit PhongPixelShader(const SurfaceUniforms& uniforms,
                            SurfaceVaryings layout = SurfaceVaryings::kPositionAndNormal);
  raster::VaryingStorage varying_storage() const override;
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;

 private:
  const SurfaceUniforms& u_;
  int normal_;  // the first of the normal's three varyings: 3, or 0 for SurfaceVaryings::kNormal
};
#if defined(GLINT_BASE_PASS_DOUBLE)
}  // namespace base_pass_double
#endif

class CartoonPixelShader final : public raster::PixelShader {
 public:
  explicit CartoonPixelShader(const SurfaceUniforms& uniforms) : u_(uniforms) {}
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;

 private:
  const SurfaceUniforms& u_;
};

// Writes the interpolated varyings 0..2 as RGB (Gouraud's colour).
class VaryingColorPixelShader final : public raster::PixelShader {
 public:
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;
};

// The base pass's shaders for uniforms.material.model, and only those: one exhaustive switch
// over the shading models (-Werror=switch: a new model is a compile error here until it has
// its shaders). The surface vertex shader is made for every model: the AOV passes draw with
// it. A Phong pass that never reads the world position (phong_reads_position) draws with a
// normal-only vertex shader of its own (SurfaceVaryings::kNormal), so the rasterizer
// interpolates 3 varyings a fragment, not 6: the same bits, the work of 3 fewer. Keeps references
// to `mesh` and `uniforms`. (Not in the precision study's double build, whose PhongPixelShader is
// another class.)
#if !defined(GLINT_BASE_PASS_DOUBLE)
class BaseShading {
 public:
  BaseShading(const mesh::TriangleMesh& mesh, const SurfaceUniforms& uniforms);
  BaseShading(const BaseShading&) = delete;
  BaseShading& operator=(const BaseShading&) = delete;
  const raster::VertexShader& vertex_shader() const { return *vs_; }
  const raster::PixelShader& pixel_shader() const { return *ps_; }
  const SurfaceVertexShader& surface_vertex_shader() const { return surface_vs_; }

 private:
  SurfaceVertexShader surface_vs_;
  std::optional<SurfaceVertexShader> normal_vs_;
  std::optional<GouraudVertexShader> gouraud_vs_;
  std::optional<PhongPixelShader> phong_ps_;
  std::optional<CartoonPixelShader> cartoon_ps_;
  std::optional<VaryingColorPixelShader> varying_ps_;
  const raster::VertexShader* vs_ = nullptr;
  const raster::PixelShader* ps_ = nullptr;
};
#endif

// AOV: the normalised world normal (surface varyings 3..5) as RGB, alpha 1.
class NormalAovPixelShader final : public raster::PixelShader {
 public:
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;
};

// AOV: 1 where the Blinn-Phong highlight of light `light_index` is inside the threshold
// region N.H >= s_t (normalised per-pixel N and H, N.L > 0), else 0; in R, alpha 1. It is
// the truth that a projected circle highlight is measured against.
class SpecularMaskPixelShader final : public raster::PixelShader {
 public:
  SpecularMaskPixelShader(const SurfaceUniforms& uniforms, int light_index, float threshold)
      : u_(uniforms), light_(light_index), threshold_(threshold) {}
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override;

 private:
  const SurfaceUniforms& u_;
  int light_;
  float threshold_;
};

}  // namespace glint::shading
