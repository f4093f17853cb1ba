#include "glint/image/image.h"

#include <set>

#include "glint/core/error.h"

namespace glint::image {

Image::Image(int width_, int height_, std::vector<std::string> channels_)
    : width(width_), height(height_), channels(std::move(channels_)) {
  GLINT_CHECK(width >= 0 && height >= 0);
  pixels.assign(static_cast<std::size_t>(width) * height * channels.size(), 0.0f);
}

int Image::channel_index(std::string_view name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == name) return static_cast<int>(i);
  return -1;
}

bool Image::is_consistent() const {
  if (width < 0 || height < 0) return false;
  if (pixels.size() != static_cast<std::size_t>(width) * height * channels.size()) return false;
  std::set<std::string> seen;
  for (const auto& c : channels)
    if (c.empty() || !seen.insert(c).second) return false;
  return true;
}

Image select_channels(const Image& image, int first, int end) {
  GLINT_CHECK(0 <= first && first <= end && end <= image.channel_count());
  Image out(image.width, image.height,
            std::vector<std::string>(image.channels.begin() + first, image.channels.begin() + end));
  const size_t from = image.channels.size(), to = out.channels.size();
  for (size_t i = 0; i < size_t(image.width) * size_t(image.height); ++i)
    for (size_t c = 0; c < to; ++c) out.pixels[i * to + c] = image.pixels[i * from + first + c];
  return out;
}

}  // namespace glint::image
