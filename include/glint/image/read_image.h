// glint/image/read_image.h -- reading any image file OpenImageIO knows, as float.
//
// The values come back as stored, only converted to float: 8-bit and 16-bit integer data
// is scaled to [0, 1] (code / 255, code / 65535), no sRGB decoding, no colour conversion, and
// no alpha (un)association (a PNG's straight alpha stays straight). Channel names are the
// file's (OpenImageIO names unnamed channels R, G, B, A, or "channelN"). Only the first
// subimage and mip level are read. This is what `glint diff` compares: the bits of the file,
// not an interpretation of them. Textures, which need an interpretation, use load_texture.h.
#pragma once

#include <filesystem>

#include "glint/image/image.h"

namespace glint {

// Throws InputError(path, "", reason) when the file is missing, not an image, or unreadable.
Image read_image(const std::filesystem::path& path);

}  // namespace glint
