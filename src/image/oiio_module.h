// src/image/oiio_module.h -- private: the interface between the image module and the
// OpenImageIO module (src/oiio/glint_oiio.cpp, built as glint_oiio.so).
//
// OpenImageIO on Debian pulls in some 250 shared libraries whose loading and static
// initialisers cost about half a second per process; glint needs it only for formats other
// than EXR and PNG. So it lives in a module loaded with dlopen when such a file is met
// (oiio_module.cpp), and a run that touches only EXR and PNG never maps it.
//
// Both sides are built by the same compiler against the same libstdc++ in the same build, so
// the entry point passes C++ types; it never throws across the boundary.
#pragma once

#include <string>

#include "glint/image/image.h"

namespace glint::image::detail {

inline constexpr const char* kOiioModuleFile = "glint_oiio.so";
// The Debian package the module's own dependencies come from (for error messages).
inline constexpr const char* kOiioPackage = "libopenimageio2.4";
inline constexpr const char* kOiioReadSymbol = "glint_oiio_read_v1";

// What the module reports about a file besides its values (load_texture.h's rules).
struct OiioFileInfo {
  std::string format_name;       // OpenImageIO's name of the format ("jpeg", "tiff", ...)
  bool is_float = false;         // half, float or double data
  bool declared_linear = false;  // oiio:ColorSpace is "Linear"
  bool straight_alpha = false;   // oiio:UnassociatedAlpha is set
};

// The entry point, extern "C" under kOiioReadSymbol: reads subimage 0, mip 0 of `path`, every
// channel as float, alpha as stored (OpenImageIO is asked not to associate it), into `image`
// (width, height, channels, pixels set directly). Returns false with a one-line `error` on
// failure.
using OiioReadFn = bool (*)(const char* path, Image& image, OiioFileInfo& info, std::string& error);

}  // namespace glint::image::detail

// The module's definition of the entry point (src/oiio/glint_oiio.cpp); the image module
// never calls it by name, only through dlsym(kOiioReadSymbol) as an OiioReadFn.
extern "C" bool glint_oiio_read_v1(const char* path, glint::image::Image& image,
                                   glint::image::detail::OiioFileInfo& info, std::string& error);
