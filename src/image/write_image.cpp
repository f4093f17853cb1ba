#include "glint/image/write_image.h"

#include <cmath>
#include <stdexcept>

#include "glint/image/srgb.h"
#include "image/image_file.h"

namespace glint::image {

namespace {

void check_writable(const std::filesystem::path& path, const Image& image) {
  if (!image.is_consistent())
    throw std::invalid_argument(path.string() + ": inconsistent image (" +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                ", " + std::to_string(image.channels.size()) + " channels, " +
                                std::to_string(image.pixels.size()) + " values)");
  if (image.width < 1 || image.height < 1 || image.channels.empty())
    throw std::invalid_argument(path.string() + ": empty image");
  const int nc = image.channel_count();
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (std::isfinite(image.pixels[i])) continue;
    const std::size_t p = i / nc;
    throw std::invalid_argument(path.string() + ": pixel (" + std::to_string(p % image.width) +
                                ", " + std::to_string(p / image.width) + ") channel " +
                                image.channels[i % nc] + " is not finite; glint never writes " +
                                "a NaN or an infinity");
  }
}

}  // namespace

void write_exr(const std::filesystem::path& path, const Image& image) {
  check_writable(path, image);
  detail::write_exr_file(path, image);
}

void write_png(const std::filesystem::path& path, const Image& image, PngEncoding encoding) {
  check_writable(path, image);
  std::vector<int> source;  // channel indices of the PNG's channels, in PNG order
  const int r = image.channel_index("R"), g = image.channel_index("G"),
            b = image.channel_index("B"), a = image.channel_index("A");
  if (r >= 0 && g >= 0 && b >= 0) {
    source = {r, g, b};
    if (a >= 0) source.push_back(a);
  } else if (image.channel_count() == 1) {
    source = {0};
  } else {
    throw std::invalid_argument(path.string() +
                                ": a PNG needs channels R, G, B (and optionally A) or exactly "
                                "one channel");
  }
  const int nc = static_cast<int>(source.size());
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  std::vector<uint8_t> codes(n * nc);
  for (std::size_t p = 0; p < n; ++p)
    for (int k = 0; k < nc; ++k) {
      const float v = image.pixels[p * image.channels.size() + source[k]];
      const bool is_alpha = source[k] == a;
      codes[p * nc + k] = (is_alpha || encoding == PngEncoding::kDisplay) ? unorm8_from_float(v)
                                                                          : srgb8_from_linear(v);
    }
  write_png_codes(path, image.width, image.height, nc, codes);
}

}  // namespace glint::image
