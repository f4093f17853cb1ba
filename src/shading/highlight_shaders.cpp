#include "glint/shading/highlight_shaders.h"

#include <algorithm>
#include <cmath>

namespace glint::shading {

HighlightVertexShader::HighlightVertexShader(const mesh::TriangleMesh& mesh,
                                             const std::vector<HighlightVertex>& vertices,
                                             const std::vector<HighlightProjection>& projections,
                                             const glm::dmat4& world_from_object,
                                             const glm::dmat4& clip_from_world)
    : mesh_(mesh),
      vertices_(vertices),
      projections_(projections),
      // The same expression as SurfaceVertexShader: the depth must match the base pass.
      clip_from_object_(clip_from_world * world_from_object) {}

raster::VaryingLayout HighlightVertexShader::varyings() const {
  raster::VaryingLayout layout;
  layout.count = 5;
  layout.modes.fill(raster::Interpolation::kPerspective);
  layout.modes[2] = layout.modes[3] = layout.modes[4] = raster::Interpolation::kFlat;
  return layout;
}

void HighlightVertexShader::shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                                           float* varyings) const {
  for (int32_t i = begin; i < end; ++i) {
    const HighlightVertex& hv = vertices_[size_t(i)];
    const HighlightProjection& proj = projections_[size_t(hv.projector)];
    const glm::dvec4 p(mesh_.positions[size_t(hv.vertex)], 1.0);
    clip[i - begin] = glm::vec4(clip_from_object_ * p);
    float* out = varyings + size_t(i - begin) * 5;  // varyings(): 5, packed
    out[0] = hv.uv.x, out[1] = hv.uv.y;             // eq. 9, computed when the draw was assembled
    out[2] = proj.tint.r, out[3] = proj.tint.g, out[4] = proj.tint.b;
  }
}

HighlightTextureSupport::HighlightTextureSupport(const raster::Texture& texture)
    : any_texels_(texture.width > 0 && texture.height > 0),
      width_(texture.width),
      height_(texture.height) {
  // No texel of non-zero alpha: lo > hi on every side, so every vertex is beyond all of them.
  for (int k = 0; k < 4; ++k) lo_[k] = INFINITY, hi_[k] = -INFINITY;
  for (int y = 0; y < texture.height; ++y)
    for (int x = 0; x < texture.width; ++x) {
      const size_t i = size_t(y) * size_t(texture.width) + size_t(x);
      const float alpha = texture.gray.empty() ? texture.texels[i].a : texture.gray[i];
      if (alpha == 0.0f) continue;
      const double c[4] = {double(x), double(y), double(x + y), double(x - y)};
      for (int k = 0; k < 4; ++k) lo_[k] = std::min(lo_[k], c[k]), hi_[k] = std::max(hi_[k], c[k]);
    }
  // Texel (i, j) is read from [i - 1, i + 1) x [j - 1, j + 1), whose x + y and x - y span
  // +-2 about i + j and i - j.
  const double reach[4] = {1.0, 1.0, 2.0, 2.0};
  for (int k = 0; k < 4; ++k) lo_[k] -= reach[k] + kMargin, hi_[k] += reach[k] + kMargin;
}

uint8_t HighlightTextureSupport::outcode(glm::vec2 uv) const {
  const double x = double(uv.x) * width_ - 0.5, y = double(uv.y) * height_ - 0.5;  // exact
  // Not NaN, not huge (and so every bit below well defined); a texture without texels
  // decides nothing.
  if (!(std::abs(x) <= kMaxTexels && std::abs(y) <= kMaxTexels) || !any_texels_) return 0;
  const double c[4] = {x, y, x + y, x - y};
  unsigned code = 0;
  for (int k = 0; k < 4; ++k)
    code |= unsigned(c[k] < lo_[k]) << (2 * k) | unsigned(c[k] > hi_[k]) << (2 * k + 1);
  return uint8_t(code);
}

HighlightPixelShader::HighlightPixelShader(const raster::Texture& texture) : texture_(texture) {
  sampler_.filter = raster::Filter::kBilinear;
  sampler_.address_u = sampler_.address_v = raster::AddressMode::kBorder;
  sampler_.border = glm::vec4(0.0f);
  gray_ = raster::is_gray_case(texture_, sampler_);
}

raster::VaryingStorage HighlightPixelShader::varying_storage() const {
  return raster::VaryingStorage::kSoA;
}

void HighlightPixelShader::shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                                        uint8_t* keep) const {
  constexpr int B = raster::kFragmentBatch;
  const float* v = in.varyings_soa;  // v[k * B + i]: u, v, then the flat tint r, g, b
  // Fragments whose four bilinear taps all fall outside the texture read only the border,
  // transparent black: the sampler would return exactly (0, 0, 0, 0) (non-negative weights
  // times zero), so they are discarded without sampling. Most of a projector's kept
  // triangles lie outside its texture's square. Taps x0 = floor(u w - 0.5) and x0 + 1 are
  // both outside iff u w - 0.5 < -1 or >= w (the same for v); NaN samples as 0 (sampler.h)
  // and so is not skipped.
  const float w = float(texture_.width), h = float(texture_.height);
  alignas(16) float us[B], vs[B];
  int index[B], n = 0;
  const int count = in.count;  // a local: the stores into keep may alias in.count
  for (int i = 0; i < count; ++i) {
    const float x = v[i] * w - 0.5f, y = v[B + i] * h - 0.5f;
    keep[i] = 0;
    if (x < -1.0f || x >= w || y < -1.0f || y >= h) continue;
    us[n] = v[i], vs[n] = v[B + i], index[n++] = i;
  }
  if (n == 0) return;
  if (gray_) {
    // A gray texture (the built-in shapes): one float a sample, every channel's value. The
    // tint is flat (each fragment's primitive's: a batch may hold several).
    alignas(32) float g[B];
    raster::sample_batch_gray(texture_, sampler_, n, us, vs, g, in.isa);
    for (int k = 0; k < n; ++k) {
      const int i = index[k];
      const glm::vec4 tint(v[2 * B + i], v[3 * B + i], v[4 * B + i], 1.0f);
      color[i] = glm::vec4(g[k]) * tint;  // texel * tint, as below
      keep[i] = g[k] > 0.0f;              // the texel's alpha
    }
    return;
  }
  glm::vec4 texels[B];
  raster::sample_batch(texture_, sampler_, n, us, vs, texels, in.isa);
  for (int k = 0; k < n; ++k) {
    const int i = index[k];
    const glm::vec4 texel = texels[k];
    color[i] = texel * glm::vec4(v[2 * B + i], v[3 * B + i], v[4 * B + i], 1.0f);
    keep[i] = texel.a > 0.0f;  // fully transparent texels write nothing
  }
}

}  // namespace glint::shading
