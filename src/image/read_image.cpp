#include "glint/image/read_image.h"

#include <system_error>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "image/read_oiio.h"

namespace glint {

namespace detail {

Image read_with_spec(const std::filesystem::path& path, OIIO::ImageSpec& spec) {
  const std::string name = path.string();
  require_regular_file(path);  // a FIFO or /dev/zero would hang or feed the reader forever
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha straight
  auto in = OIIO::ImageInput::open(name, &config);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = "not an image file OpenImageIO can read";
    throw InputError(name, "", "cannot read image: " + why);
  }
  spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1)
    throw InputError(name, "",
                     "unsupported image shape (" + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + "x" + std::to_string(spec.depth) + ", " +
                         std::to_string(spec.nchannels) + " channels)");
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.channelnames;
  image.channels.resize(spec.nchannels);
  for (int c = 0; c < spec.nchannels; ++c)
    if (image.channels[c].empty()) image.channels[c] = "channel" + std::to_string(c);
  image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    std::string why = in->geterror();
    throw InputError(name, "", "cannot read pixels: " + (why.empty() ? "truncated?" : why));
  }
  in->close();
  if (!image.is_consistent()) throw InputError(name, "", "duplicate or empty channel names");
  return image;
}

}  // namespace detail

Image read_image(const std::filesystem::path& path) {
  OIIO::ImageSpec spec;
  return detail::read_with_spec(path, spec);
}

}  // namespace glint
