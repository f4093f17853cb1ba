// glint/image/read_image.h -- reading an image file as float: EXR and PNG by glint itself
// (OpenEXR, libpng), any other format OpenImageIO knows through the OpenImageIO module.
//
// The values come back as stored, only converted to float: 8-bit, 16-bit and (EXR) 32-bit
// unsigned integer data is scaled to [0, 1] (code * (1.0f / 255), code * (1.0f / 65535),
// float(code) * (1.0f / 4294967295), in float), half and float exactly, no sRGB decoding, no
// colour conversion, and no alpha (un)association (a PNG's straight alpha stays straight).
// Every value goes to the channel of its name, never by its place in the file (an EXR stores
// its channels sorted by name: A, B, G, R). Channel names and their order are OpenImageIO
// 2.4's, whichever reader runs: a PNG's are Y; Y, A; R, G, B; or R, G, B, A (palettes become
// RGB, tRNS becomes A, 1- to 4-bit grey becomes 8-bit); an EXR's are the file's, by layer,
// then R, G, B, A, Z first (X, Y, Z in a layer that has them), then by name; other formats'
// are OpenImageIO's, by position (R, G, B, A as the format defines them). Only the first mip
// level is read. EXRs in B44, B44A, DWAA or DWAB compression, which OpenEXR 3.1.5's C core
// does not decode correctly, are read through the OpenImageIO module (its C++ library), after
// the same checks. This is what `glint diff` compares: the bits of the file, not an
// interpretation of them.
// Textures, which need an interpretation, use load_texture.h.
//
// Refused (InputError, before any pixel memory is allocated): a path that is not a regular
// file (directory, FIFO, device), an empty file, a .png or .exr whose content is not that
// format, a declared size over 2^28 values or more than the file's bytes can hold at the
// compression's largest ratio, corrupt or truncated data, a multi-part, deep or subsampled
// EXR. A format other than EXR and PNG when the OpenImageIO module is missing or does not
// load: the message names the file, the format and the package.
#pragma once

#include <filesystem>

#include "glint/image/image.h"

namespace glint::image {

// Throws InputError(path, place, reason) when the file is missing, not an image, refused
// (above) or unreadable.
Image read_image(const std::filesystem::path& path);

struct ImagePair {
  Image a, b;
};

// read_image of two files at once: `a` on the calling thread, `b` on a thread of its own
// (decompression is most of a comparison's time, and two files decode in about the time of
// one on two cores). Both reads always run to their end; throws a's exception when a fails,
// else b's, so the message is the one reading a then b would give.
ImagePair read_image_pair(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace glint::image
