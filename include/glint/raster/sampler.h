// glint/raster/sampler.h -- the texture sampler, as a GPU samples.
//
// Conventions
//  - Textures are float RGBA, row-major from the top-left texel; texture coordinate (0,0) is
//    the top-left corner of texel (0,0), (1,1) the bottom-right corner of the last texel.
//  - Direct3D texel convention: texel centres sit at (i + 0.5) / size. Bilinear filtering
//    takes the four texels around u * size - 0.5 with weights from its fraction.
//  - Address modes apply per axis to integer texel indices after that shift: clamp (to the
//    edge texel), wrap (repeat), border (indices outside read the border colour).
//  - No mip-mapping: no scene needs it (the highlight textures are magnified or near 1:1).
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace glint::raster {

struct Texture {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;  // [height * width], linear RGBA (alpha premultiplied or not:
                                  // the sampler does not care, it only filters)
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

}  // namespace glint::raster
