// src/image/read_oiio.h -- private: one file through OpenImageIO, with its spec, for
// read_image and load_texture.
#pragma once

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "glint/image/image.h"

namespace glint::detail {

// Reads subimage 0, mip 0, all channels as float, alpha as stored (OpenImageIO is asked not
// to associate it). Returns the file's spec in `spec`. Throws InputError(path, "", reason).
Image read_with_spec(const std::filesystem::path& path, OIIO::ImageSpec& spec);

}  // namespace glint::detail
