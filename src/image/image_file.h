// src/image/image_file.h -- private to the image module: how a file is recognised, checked
// before anything is allocated, and read by the reader that fits it.
//
// EXR and PNG are read and written here, through OpenEXR and libpng (cheap to load, on every
// hot path: render, diff, golden). Any other format goes to the OpenImageIO module
// (oiio_module.h), loaded with dlopen only when such a file is met.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "glint/image/image.h"

namespace glint::image::detail {

// The largest image a reader allocates: 2^28 float values (1 GiB), e.g. 8192 x 8192 RGBA.
// A file declaring more is refused before any pixel memory is allocated.
inline constexpr std::uint64_t kMaxImageValues = std::uint64_t(1) << 28;

enum class FileKind { kPng, kExr, kOther };

struct ImageFile {
  FileKind kind = FileKind::kOther;
  std::string format;       // for messages: "PNG", "OpenEXR", "JPEG", "TIFF", ... or "unknown"
  std::uintmax_t size = 0;  // bytes
};

// Checks that `path` names a non-empty regular file (not a directory, device or FIFO) and
// recognises its format by its first bytes. A name ending in .png or .exr whose content is
// not that format is refused here, so a damaged PNG or EXR never loads OpenImageIO.
// Throws InputError(path, "", reason).
ImageFile inspect_image_file(const std::filesystem::path& path);

// What load_texture needs to know besides the values (load_texture.h).
struct ReadResult {
  Image image;
  bool is_float = false;         // stored as half, float or double
  bool declared_linear = false;  // the file says its values are linear (PNG: gAMA 1.0)
  bool straight_alpha = false;   // alpha is not premultiplied (PNG always)
};

// The readers. Each throws InputError(path, "", reason). Values as stored, converted to
// float as OpenImageIO 2.4 does (integer code * (1.0f / max code)), channel names and order
// as OpenImageIO 2.4 reports them, so that `glint diff` and textures see what they saw when
// everything went through OpenImageIO.
ReadResult read_png(const std::filesystem::path& path, const ImageFile& file);
ReadResult read_exr(const std::filesystem::path& path, const ImageFile& file);
// Through the OpenImageIO module; throws InputError naming the file, the format and the
// package when the module is missing or does not load.
ReadResult read_with_oiio(const std::filesystem::path& path, const ImageFile& file);

// Writes `image` (consistent, not empty; values not checked) as a float32 ZIP scanline EXR
// through write_atomically; throws std::runtime_error with OpenEXR's message.
void write_exr_file(const std::filesystem::path& path, const Image& image);

// Any file: inspect_image_file, then the reader for its kind.
ReadResult read_any(const std::filesystem::path& path);

// Refuses (InputError) an image of width x height x channels values over kMaxImageValues,
// or one whose raw data (`raw_bytes`) could not fit in `file_size` bytes at `max_ratio`
// (the compression's largest possible ratio; 0: no bound known).
void check_declared_size(const std::filesystem::path& path, const std::string& format,
                         std::uint64_t width, std::uint64_t height, std::uint64_t channels,
                         std::uint64_t raw_bytes, std::uintmax_t file_size, double max_ratio);

}  // namespace glint::image::detail
