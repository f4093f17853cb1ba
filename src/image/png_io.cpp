// PNG reading and writing through libpng.
//
// libpng reports errors by longjmp. Each function that calls setjmp below holds only plain
// data created before the setjmp (the C++ objects live in its callers), so the jump skips no
// destructor; the messages land in a fixed buffer and become exceptions after the jump.
#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/image/write_image.h"
#include "image/image_file.h"

namespace glint::image {

namespace {

namespace fs = std::filesystem;

struct PngError {
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // ancillary chunk trouble: not glint's

void read_bytes(png_structp png, png_bytep data, std::size_t n) {
  if (std::fread(data, 1, n, static_cast<std::FILE*>(png_get_io_ptr(png))) != n)
    png_error(png, "the file ends early (truncated?)");
}

struct PngReader {
  PngError error;
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int file_bit_depth = 0, file_channels = 0;  // as stored
  int bit_depth = 0, channels = 0;            // as delivered, after expansion
  std::size_t row_bytes = 0;                  // as delivered
  bool declared_linear = false;
};

// libpng's part of the header: IHDR, sRGB/gAMA, and the expansions every file gets: palette
// to RGB, grey below 8 bits to 8, tRNS to alpha; 16-bit samples in host order. These are
// OpenImageIO 2.4's, so the values come out as they did through it.
bool read_header(PngReader& r, PngHeader& h) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_set_read_fn(r.png, r.file, read_bytes);
  png_read_info(r.png, r.info);
  h.width = png_get_image_width(r.png, r.info);
  h.height = png_get_image_height(r.png, r.info);
  h.file_bit_depth = png_get_bit_depth(r.png, r.info);
  h.file_channels = png_get_channels(r.png, r.info);
  double gamma = 0;
  if (!png_get_valid(r.png, r.info, PNG_INFO_sRGB) && png_get_gAMA(r.png, r.info, &gamma) &&
      gamma > 0) {
    // OpenImageIO rounds the decoding gamma to hundredths; 1.00 means linear.
    const float g = std::roundf(static_cast<float>(100.0 * float(1.0 / gamma))) / 100.0f;
    h.declared_linear = g == 1.0f;
  }
  png_set_expand(r.png);
  if (h.file_bit_depth == 16) png_set_swap(r.png);  // PNG is big-endian; x86 is not
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  h.bit_depth = png_get_bit_depth(r.png, r.info);
  h.channels = png_get_channels(r.png, r.info);
  h.row_bytes = png_get_rowbytes(r.png, r.info);
  return true;
}

bool read_rows(PngReader& r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

struct PngWriter {
  PngError error;
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriter() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    if (file) std::fclose(file);
  }
};

// IHDR, an sRGB chunk (with its gAMA and cHRM, as OpenImageIO wrote them), the rows. No
// tIME or text chunk: the same codes always give the same bytes.
bool write_all(PngWriter& w, int width, int height, int color_type, png_bytep* rows) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, w.file);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(w.png, w.info, PNG_sRGB_INTENT_ABSOLUTE);
  png_write_info(w.png, w.info);
  png_write_image(w.png, rows);
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

namespace detail {

ReadResult read_png(const fs::path& path, const ImageFile& file) {
  const std::string name = path.string();
  PngReader r;
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) throw InputError(name, "", "cannot open for reading");
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.error, on_error, on_warning);
  if (r.png) r.info = png_create_info_struct(r.png);
  if (!r.png || !r.info) throw std::runtime_error("libpng: out of memory");
  PngHeader h;
  if (!read_header(r, h))
    throw InputError(name, "", std::string("corrupt PNG: ") + r.error.message);
  // The image data is one zlib stream of (filter byte + row) per row; deflate's largest
  // ratio is 1032:1, so a file this size cannot hold more.
  const std::uint64_t stored_row =
      (std::uint64_t(h.width) * h.file_channels * h.file_bit_depth + 7) / 8 + 1;
  check_declared_size(path, "PNG", h.width, h.height, std::uint64_t(h.channels),
                      stored_row * h.height, file.size, 1032);

  const std::size_t n = std::size_t(h.width) * h.height * h.channels;
  std::vector<unsigned char> data(h.row_bytes * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = data.data() + y * h.row_bytes;
  if (!read_rows(r, rows.data()))
    throw InputError(name, "", std::string("corrupt PNG: ") + r.error.message);

  ReadResult out;
  out.straight_alpha = true;  // PNG's alpha is straight by definition
  out.declared_linear = h.declared_linear;
  Image& img = out.image;
  img.width = static_cast<int>(h.width);
  img.height = static_cast<int>(h.height);
  // OpenImageIO's names: one channel "Y", two "Y", "A", else R, G, B (, A).
  static const char* const kNames[4][4] = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  for (int c = 0; c < h.channels; ++c) img.channels.emplace_back(kNames[h.channels - 1][c]);
  img.pixels.resize(n);
  // Integer code * (1 / max code) in float, OpenImageIO's conversion, not code / max.
  if (h.bit_depth == 16) {
    const float scale = 1.0f / 65535.0f;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t code;
      std::memcpy(&code, data.data() + 2 * i, 2);
      img.pixels[i] = static_cast<float>(code) * scale;
    }
  } else {
    const float scale = 1.0f / 255.0f;
    for (std::size_t i = 0; i < n; ++i) img.pixels[i] = static_cast<float>(data[i]) * scale;
  }
  return out;
}

}  // namespace detail

void write_png_codes(const fs::path& path, int width, int height, int channels,
                     const std::vector<uint8_t>& codes) {
  if (width < 1 || height < 1 || (channels != 1 && channels != 3 && channels != 4) ||
      codes.size() != std::size_t(width) * height * channels)
    throw std::invalid_argument(path.string() + ": PNG codes for " + std::to_string(width) + "x" +
                                std::to_string(height) + "x" + std::to_string(channels) +
                                " do not fit (" + std::to_string(codes.size()) + " values)");
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(codes.data() + std::size_t(y) * width * channels);
  write_atomically(path, [&](const fs::path& temp) {
    PngWriter w;
    w.file = std::fopen(temp.c_str(), "wb");
    if (!w.file)
      throw std::runtime_error(temp.string() + ": cannot create: " + std::strerror(errno));
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.error, on_error, on_warning);
    if (w.png) w.info = png_create_info_struct(w.png);
    if (!w.png || !w.info) throw std::runtime_error("libpng: out of memory");
    if (!write_all(w, width, height, color_type, rows.data()))
      throw std::runtime_error(temp.string() + ": cannot write PNG: " + w.error.message);
    std::FILE* f = w.file;
    w.file = nullptr;
    if (std::fflush(f) != 0 || std::ferror(f) != 0) {
      std::fclose(f);
      throw std::runtime_error(temp.string() + ": cannot write PNG: " + std::strerror(errno));
    }
    if (std::fclose(f) != 0)
      throw std::runtime_error(temp.string() + ": cannot write PNG: " + std::strerror(errno));
  });
}

}  // namespace glint::image
