// src/oiio/glint_oiio.cpp -- the OpenImageIO module (glint_oiio.so): reads the image formats
// glint does not read itself (JPEG, TIFF, HDR, ...). Loaded with dlopen by the image module
// only when such a file is met (src/image/oiio_module.h says why); nothing else links it.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "image/oiio_module.h"

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Copies `text` into the C buffer, cut to fit, NUL-ended.
void put(const std::string& text, char* out, std::size_t size) {
  if (size == 0) return;
  const std::size_t n = std::min(text.size(), size - 1);
  std::memcpy(out, text.data(), n);
  out[n] = '\0';
}

bool read(const char* path, GlintOiioAllocateFn allocate, void* user, GlintOiioInfo& info,
          std::string& error) {
  // One thread: the conversion to float is per value, and OpenImageIO's pool is not needed.
  // Set once, by the first call, under the thread-safe initialisation of a local static:
  // `glint diff` reads its two images on two threads (read_image_pair), and the attribute
  // resizes OpenImageIO's thread pool, so two calls at once could meet inside it and abort
  // ("thread.cpp:127: size: Assertion 'm_size == ...' failed", seen once in the package test).
  [[maybe_unused]] static const bool single_thread = [] { return OIIO::attribute("threads", 1); }();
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
  put(in->format_name(), info.format_name, sizeof info.format_name);
  info.is_float = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                  spec.format.basetype == OIIO::TypeDesc::HALF ||
                  spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  const std::string colorspace = spec.get_string_attribute("oiio:ColorSpace");
  info.declared_linear = colorspace == "Linear" || colorspace == "linear";
  info.straight_alpha = spec.get_int_attribute("oiio:UnassociatedAlpha") != 0;
  std::vector<std::string> names = spec.channelnames;
  names.resize(spec.nchannels);
  for (int c = 0; c < spec.nchannels; ++c)
    if (names[c].empty()) names[c] = "channel" + std::to_string(c);
  std::vector<const char*> name_ptrs;
  for (const auto& n : names) name_ptrs.push_back(n.c_str());
  float* const pixels = allocate(user, spec.width, spec.height, spec.nchannels, name_ptrs.data());
  if (!pixels) {
    error = "glint could not take the image's memory";
    return false;
  }
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels)) {
    std::string why = one_line(in->geterror());
    error = "cannot read pixels: " + (why.empty() ? "truncated?" : why);
    return false;
  }
  in->close();
  return true;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int glint_oiio_read_v2(
    const char* path, GlintOiioAllocateFn allocate, void* user, GlintOiioInfo* info, char* error,
    std::size_t error_size) {
  std::string message;
  try {
    *info = GlintOiioInfo{};
    if (read(path, allocate, user, *info, message)) return 1;
  } catch (const std::exception& e) {
    message = one_line(e.what());
  } catch (...) {
    message = "unknown error in OpenImageIO";
  }
  put(message, error, error_size);
  return 0;
}

// The loader checks that the symbol's type matches the header's.
static_assert(std::is_same_v<decltype(&glint_oiio_read_v2), GlintOiioReadFn>);
