// src/oiio/glint_oiio.cpp -- the OpenImageIO module (glint_oiio.so): reads the image formats
// glint does not read itself (JPEG, TIFF, HDR, ...). Loaded with dlopen by the image module
// only when such a file is met (src/image/oiio_module.h says why); nothing else links it.
#include <OpenImageIO/imageio.h>

#include "image/oiio_module.h"

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

bool read(const char* path, glint::image::Image& image, glint::image::detail::OiioFileInfo& info,
          std::string& error) {
  // One thread: the conversion to float is per value, and OpenImageIO's pool is not needed.
  OIIO::attribute("threads", 1);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha straight
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string why = one_line(OIIO::geterror());
    error = "cannot read image: " + (why.empty() ? "not an image file OpenImageIO can read" : why);
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1) {
    error = "unsupported image shape (" + std::to_string(spec.width) + "x" +
            std::to_string(spec.height) + "x" + std::to_string(spec.depth) + ", " +
            std::to_string(spec.nchannels) + " channels)";
    return false;
  }
  const unsigned long long values =
      static_cast<unsigned long long>(spec.width) * spec.height * spec.nchannels;
  if (values > (1ull << 28)) {  // detail::kMaxImageValues, as the readers of EXR and PNG
    error = "declares " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
            " pixels of " + std::to_string(spec.nchannels) +
            " channels, over glint's image memory budget of 2^28 values";
    return false;
  }
  info.format_name = in->format_name();
  info.is_float = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                  spec.format.basetype == OIIO::TypeDesc::HALF ||
                  spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  const std::string colorspace = spec.get_string_attribute("oiio:ColorSpace");
  info.declared_linear = colorspace == "Linear" || colorspace == "linear";
  info.straight_alpha = spec.get_int_attribute("oiio:UnassociatedAlpha") != 0;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.channelnames;
  image.channels.resize(spec.nchannels);
  for (int c = 0; c < spec.nchannels; ++c)
    if (image.channels[c].empty()) image.channels[c] = "channel" + std::to_string(c);
  image.pixels.resize(static_cast<std::size_t>(values));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    std::string why = one_line(in->geterror());
    error = "cannot read pixels: " + (why.empty() ? "truncated?" : why);
    return false;
  }
  in->close();
  return true;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool glint_oiio_read_v1(
    const char* path, glint::image::Image& image, glint::image::detail::OiioFileInfo& info,
    std::string& error) {
  try {
    return read(path, image, info, error);
  } catch (const std::exception& e) {
    error = one_line(e.what());
    return false;
  }
}

// The loader checks that the symbol's type matches the header's.
static_assert(std::is_same_v<decltype(&glint_oiio_read_v1), glint::image::detail::OiioReadFn>);
