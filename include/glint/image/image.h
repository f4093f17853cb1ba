// glint/image/image.h -- the in-memory image every glint stage hands to the image module.
//
// The image module is responsible for getting float images in and out of files: EXR
// (float32, ZIP; through OpenEXR) and PNG (8-bit sRGB; through libpng) writing and reading,
// any other format read through OpenImageIO in a module loaded only when such a file is met
// (src/image/oiio_module.h), and textures for the sampler. It does no colour management
// beyond the sRGB transfer curve, no resampling and no tone mapping.
//
// Conventions
//  - Pixels are float, channel-interleaved, row-major with row 0 at the TOP of the picture
//    (as EXR and PNG store them): pixels[(y * width + x) * #channels + c].
//  - Channel names are free strings ("R", "G", "B", "A", "Z", "N.x", ...). Code must find a
//    channel by name (channel_index), never assume an index: EXR stores channels sorted by
//    name, so a file read back may list them in another order than they were written.
//  - Colour channels are linear (scene-referred); sRGB encoding happens only in write_png.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glint::image {

struct Image {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // #C names, unique
  std::vector<float> pixels;          // height * width * #C, interleaved, row 0 = top

  Image() = default;
  // A width x height image with the given channels, every value 0.
  Image(int width, int height, std::vector<std::string> channels);

  int channel_count() const { return static_cast<int>(channels.size()); }
  // Index of the channel named `name`, or -1 when absent.
  int channel_index(std::string_view name) const;

  std::size_t offset(int x, int y, int c) const {
    return (static_cast<std::size_t>(y) * width + x) * channels.size() + c;
  }
  float& at(int x, int y, int c) { return pixels[offset(x, y, c)]; }
  float at(int x, int y, int c) const { return pixels[offset(x, y, c)]; }

  // True when pixels.size() == width * height * #C, sizes are non-negative and channel
  // names are non-empty and unique.
  bool is_consistent() const;
};

// The channels [first, end) of `image` (in its channel order) as an image of their own.
Image select_channels(const Image& image, int first, int end);

}  // namespace glint::image
