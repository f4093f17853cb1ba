#include "glint/image/load_texture.h"

#include <cmath>

#include "glint/core/error.h"
#include "glint/image/srgb.h"
#include "image/image_file.h"

namespace glint::image {

raster::Texture load_texture(const std::filesystem::path& path) {
  const std::string name = path.string();
  const detail::ReadResult file = detail::read_any(path);
  const Image& image = file.image;

  // Which file channels feed R, G, B, A (-1: constant 1 for A).
  int src[4] = {0, 0, 0, -1};
  const int nc = image.channel_count();
  const int r = image.channel_index("R"), g = image.channel_index("G"),
            b = image.channel_index("B"), a = image.channel_index("A");
  if (nc == 1) {
    src[1] = src[2] = 0;
  } else if (nc == 2) {
    src[3] = 1;
  } else if (nc == 3 || nc == 4) {
    src[0] = 0, src[1] = 1, src[2] = 2;
    if (nc == 4) src[3] = 3;
    if (r >= 0 && g >= 0 && b >= 0) src[0] = r, src[1] = g, src[2] = b;  // names win
    if (nc == 4 && a >= 0) src[3] = a;
  } else if (r >= 0 && g >= 0 && b >= 0) {
    src[0] = r, src[1] = g, src[2] = b, src[3] = a;
  } else {
    throw InputError(name, "",
                     std::to_string(nc) + " channels and no R, G, B: not usable as a texture");
  }

  const bool decode_srgb = !file.is_float && !file.declared_linear;
  const bool straight_alpha = src[3] >= 0 && file.straight_alpha;

  raster::Texture texture;
  texture.width = image.width;
  texture.height = image.height;
  texture.texels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < nc; ++c)
        if (!std::isfinite(image.at(x, y, c)))
          throw InputError(name,
                           "texel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                               image.channels[c],
                           "not a finite number");
      float v[4];
      for (int k = 0; k < 3; ++k) {
        const float raw = image.at(x, y, src[k]);
        v[k] = decode_srgb ? static_cast<float>(srgb_decode(raw)) : raw;
      }
      v[3] = src[3] >= 0 ? image.at(x, y, src[3]) : 1.0f;
      if (straight_alpha)
        for (int k = 0; k < 3; ++k) v[k] *= v[3];
      texture.texels[static_cast<std::size_t>(y) * image.width + x] = {v[0], v[1], v[2], v[3]};
    }
  return texture;
}

}  // namespace glint::image
