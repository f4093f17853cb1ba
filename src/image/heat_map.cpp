#include "glint/image/heat_map.h"

#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "glint/core/error.h"

namespace glint {

Image heat_map(const std::vector<float>& values, int width, int height, double scale,
               const std::string& map_name) {
  GLINT_CHECK(width >= 1 && height >= 1);
  GLINT_CHECK(values.size() == static_cast<std::size_t>(width) * height);
  GLINT_CHECK(scale > 0 && std::isfinite(scale));
  OIIO::ImageBuf normalised(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
  std::vector<float> t(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i] / scale;
    t[i] = std::isnan(v) ? 1.0f : static_cast<float>(v < 0 ? 0 : (v > 1 ? 1 : v));
  }
  normalised.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, t.data());
  // nthreads = 1: the map is a per-pixel lookup, but keep OpenImageIO's pool out of it.
  OIIO::ImageBuf coloured = OIIO::ImageBufAlgo::color_map(normalised, 0, map_name, {}, 1);
  if (coloured.has_error() || coloured.nchannels() != 3)
    throw std::runtime_error("color_map '" + map_name + "' failed: " + coloured.geterror());
  Image out(width, height, {"R", "G", "B"});
  coloured.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, out.pixels.data());
  return out;
}

}  // namespace glint
