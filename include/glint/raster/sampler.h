// glint/raster/sampler.h -- the texture sampler, as a GPU samples.
//
// Conventions
//  - Textures are float RGBA, row-major from the top-left texel; texture coordinate (0,0) is
//    the top-left corner of texel (0,0), (1,1) the bottom-right corner of the last texel.
//    A texture whose four channels are equal may be stored with one float per texel
//    (Texture::gray, read as (g, g, g, g): a GPU's R32F with an RRRR swizzle); it samples to
//    the same bits as its RGBA copy, in a quarter of the memory.
//  - Direct3D texel convention: texel centres sit at (i + 0.5) / size. Bilinear filtering
//    takes the four texels around u * size - 0.5 with weights from its fraction.
//  - Address modes apply per axis to integer texel indices after that shift: clamp (to the
//    edge texel), wrap (repeat), border (indices outside read the border colour).
//  - Nearest picks texel floor(u * size) (the texel whose square contains the point; on a
//    texel boundary, the higher one). Bilinear, in this float order (no FMA):
//      x = u * width - 0.5; x0 = floor(x); fx = x - x0  (the same for y)
//      top = t00 * (1 - fx) + t10 * fx; bottom = t01 * (1 - fx) + t11 * fx
//      result = top * (1 - fy) + bottom * fy
//    with t00 at (x0, y0), t10 at (x0 + 1, y0), t01 at (x0, y0 + 1), t11 at (x0 + 1, y0 + 1)
//    after addressing. Wrap is a true modulo (negative indices wrap from the end). A NaN
//    texel coordinate is taken as 0 and |coordinate| is clamped to 2^30 texels.
//  - No mip-mapping: no scene needs it (the highlight textures are magnified or near 1:1).
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "glint/core/vector_isa.h"

namespace glint::raster {

struct Texture {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;  // [height * width], linear RGBA (alpha premultiplied or not:
                                  // the sampler does not care, it only filters)
  std::vector<float> gray;        // or [height * width], each texel (g, g, g, g); exactly one
                                  // of the two holds the texels
};

enum class Filter : uint8_t { kNearest, kBilinear };
enum class AddressMode : uint8_t { kClamp, kWrap, kBorder };

struct SamplerState {
  Filter filter = Filter::kBilinear;
  AddressMode address_u = AddressMode::kClamp;
  AddressMode address_v = AddressMode::kClamp;
  glm::vec4 border = glm::vec4(0);  // transparent black
};

// Samples `texture` at `uv`. Float arithmetic in a fixed order, so a GPU port can match it.
glm::vec4 sample(const Texture& texture, const SamplerState& state, glm::vec2 uv);

// sample() at (u[i], v[i]) into out[i] for i < count: the same values, bit for bit, without
// a call and a texture check per sample (a pixel shader's batch). With VectorIsa::kAvx2 the
// highlight shader's case (bilinear, border on both axes, a gray texture, a border whose
// channels are one value) runs eight samples at a time, each lane the scalar operations.
void sample_batch(const Texture& texture, const SamplerState& state, int count, const float* u,
                  const float* v, glm::vec4* out, VectorIsa isa = VectorIsa::kBaseline);

// True for the highlight shader's case of sample_batch: bilinear, border on both axes, a gray
// texture, a border whose four channels have the same bits. Every sample's four channels are
// then equal.
bool is_gray_case(const Texture& texture, const SamplerState& state);

// The gray case (is_gray_case must hold): out[i] = the value of every channel of
// sample(texture, state, (u[i], v[i])), bit for bit, for i < count; one float a sample, where
// sample_batch writes four. With VectorIsa::kAvx2 eight samples at a time.
void sample_batch_gray(const Texture& texture, const SamplerState& state, int count, const float* u,
                       const float* v, float* out, VectorIsa isa = VectorIsa::kBaseline);

}  // namespace glint::raster
