// glint/image/write_image.h -- writing glint's output images: EXR for data, PNG for eyes.
//
// Both writers go through glint::write_atomically: the file appears complete or not at all,
// and an existing file is left untouched when anything fails. Both refuse an image holding
// a NaN or an infinity (std::invalid_argument naming pixel and channel): glint is ground
// truth and never writes a non-finite value. Both refuse an inconsistent Image
// (Image::is_consistent) the same way. Failures of the file's library (OpenEXR, libpng) or of
// the disk throw std::runtime_error.
//
// Neither file holds a time or any other attribute that changes between runs: the same image
// always gives the same bytes (the README's "bit-identical on every run" covers the files).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "glint/image/image.h"

namespace glint::image {

// Writes `image` as OpenEXR, whatever the extension of `path`: every channel float32 (never
// half), ZIP compression, channel names exactly as given (EXR itself stores them sorted by
// name; read back by name). Scanline file, no tiling, no extra metadata.
void write_exr(const std::filesystem::path& path, const Image& image);

// How write_png turns R, G, B values into 8-bit codes.
enum class PngEncoding {
  kLinearToSrgb,  // values are linear light: clamp to [0,1], sRGB-encode, round (srgb.h)
  kDisplay,       // values are already display-referred (a colour map): clamp, round
};

// Writes `image` as an 8-bit PNG: R, G, B (found by name) and A when present; or, for an
// image without R, G, B and with exactly one channel (any name), a grey PNG. A is never
// sRGB-encoded, only clamped and rounded. Values are written as they are: no alpha
// (un)premultiplication, so an image with A = 1 everywhere (a render) is exact. Throws
// std::invalid_argument for other channel sets.
void write_png(const std::filesystem::path& path, const Image& image,
               PngEncoding encoding = PngEncoding::kLinearToSrgb);

// Writes 8-bit codes as they are (already encoded): `channels` 1 (grey), 3 (RGB) or 4 (RGBA,
// straight alpha), codes[(y * width + x) * channels + c], row 0 at the top. The file is
// tagged sRGB like write_png's. Throws std::invalid_argument when the sizes do not fit.
void write_png_codes(const std::filesystem::path& path, int width, int height, int channels,
                     const std::vector<uint8_t>& codes);

}  // namespace glint::image
