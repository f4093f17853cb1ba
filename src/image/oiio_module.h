// src/image/oiio_module.h -- private: the interface between the image module and the
// OpenImageIO module (src/oiio/glint_oiio.cpp, built as glint_oiio.so).
//
// OpenImageIO on Debian pulls in some 250 shared libraries whose loading and static
// initialisers cost about half a second per process; glint needs it only for formats other
// than EXR and PNG. So it lives in a module loaded with dlopen when such a file is met
// (oiio_module.cpp), and a run that touches only EXR and PNG never maps it.
//
// The entry point is C, with C types only: build/glint carries its own copy of the C++
// runtime (linked -static-libstdc++, which saves it loading libstdc++.so at every start),
// while the module and OpenImageIO use libstdc++.so. Two runtimes in one process are safe
// only when no C++ object (string, vector), allocation or exception crosses between them,
// so none does: the module asks glint for the pixels' memory through a callback and writes
// floats into it, reports facts in a plain struct and errors as text, and never throws
// across the boundary (nor does the callback).
#pragma once

#include <cstddef>

extern "C" {

// What the module reports about a file besides its values (load_texture.h's rules).
struct GlintOiioInfo {
  char format_name[64];  // OpenImageIO's name of the format ("jpeg", "tiff", ...), NUL-ended
  int is_float;          // half, float or double data
  int declared_linear;   // oiio:ColorSpace is "Linear"
  int straight_alpha;    // oiio:UnassociatedAlpha is set
};

// Called by the module once it knows the image's shape (`names`: `channels` NUL-ended
// names): returns memory for width * height * channels floats, interleaved, row 0 at the
// top, which the module fills; or null when glint refuses or cannot allocate it (the
// module then fails the read). Never throws.
using GlintOiioAllocateFn = float* (*)(void* user, int width, int height, int channels,
                                       const char* const* names);

// The entry point, under kOiioReadSymbol: reads subimage 0, mip 0 of `path`, every channel
// as float, alpha as stored (OpenImageIO is asked not to associate it), into the memory
// `allocate(user, ...)` gives. Returns 1, or 0 with a one-line NUL-ended message in
// error[0, error_size).
using GlintOiioReadFn = int (*)(const char* path, GlintOiioAllocateFn allocate, void* user,
                                GlintOiioInfo* info, char* error, std::size_t error_size);

// The module's definition of the entry point (src/oiio/glint_oiio.cpp); the image module
// never calls it by name, only through dlsym(kOiioReadSymbol) as a GlintOiioReadFn.
int glint_oiio_read_v2(const char* path, GlintOiioAllocateFn allocate, void* user,
                       GlintOiioInfo* info, char* error, std::size_t error_size);
}

namespace glint::image::detail {

inline constexpr const char* kOiioModuleFile = "glint_oiio.so";
// The Debian package the module's own dependencies come from (for error messages).
inline constexpr const char* kOiioPackage = "libopenimageio2.4";
inline constexpr const char* kOiioReadSymbol = "glint_oiio_read_v2";

}  // namespace glint::image::detail
