// tests/support/image_files.h -- image files for tests, made and inspected with OpenEXR and
// libpng directly, not with the code under test: EXRs holding NaN and Inf (which
// glint::image::write_exr refuses), the header facts of an EXR, the raw codes of a PNG.
#pragma once

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <png.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "glint/image/image.h"

namespace glint::test {

// Writes `img` as it is (NaN and Inf included) with the given compression and per-channel
// type (Imf::FLOAT or Imf::HALF; Imf::UINT stores each value's 32 bits as the integer, so
// that codes above 2^24 occur), scanline or tiled (tile > 0: tiles of tile x tile).
inline void write_raw_exr(const std::filesystem::path& path, const image::Image& img,
                          Imf::Compression compression = Imf::ZIP_COMPRESSION,
                          Imf::PixelType type = Imf::FLOAT, int tile = 0) {
  Imf::Header header(img.width, img.height);
  header.compression() = compression;
  if (tile > 0) header.setTileDescription(Imf::TileDescription(tile, tile, Imf::ONE_LEVEL));
  const std::size_t nc = img.channels.size();
  // HALF slices need half data: convert a copy.
  std::vector<Imath::half> halves;
  if (type == Imf::HALF)
    for (float v : img.pixels) halves.push_back(Imath::half(v));
  const std::size_t size = type == Imf::HALF ? 2 : 4;
  // UINT: the float's bits, read as an unsigned integer (float data of the same size).
  char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves.data())
                                 : reinterpret_cast<char*>(const_cast<float*>(img.pixels.data()));
  Imf::FrameBuffer fb;
  for (std::size_t c = 0; c < nc; ++c) {
    header.channels().insert(img.channels[c], Imf::Channel(type));
    fb.insert(img.channels[c], Imf::Slice(type, base + c * size, nc * size, img.width * nc * size));
  }
  if (tile > 0) {
    Imf::TiledOutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  } else {
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(img.height);
  }
}

struct ExrFacts {
  Imf::Compression compression;
  bool tiled;
  std::vector<Imf::PixelType> types;  // per channel, in the file's (sorted) order
  std::vector<std::string> names;
  std::vector<std::string> attributes;  // every header attribute's name
};

inline ExrFacts exr_facts(const std::filesystem::path& path) {
  Imf::InputFile in(path.c_str());
  ExrFacts f{in.header().compression(), in.header().hasTileDescription(), {}, {}, {}};
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    f.names.push_back(it.name());
    f.types.push_back(it.channel().type);
  }
  for (auto it = in.header().begin(); it != in.header().end(); ++it)
    f.attributes.push_back(it.name());
  return f;
}

// One channel of an EXR as float, row-major, row 0 first as the file stores it.
inline std::vector<float> exr_channel(const std::filesystem::path& path, const std::string& name) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> v(std::size_t(w) * h);
  Imf::FrameBuffer fb;
  fb.insert(name, Imf::Slice::Make(Imf::FLOAT, v.data(), dw));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return v;
}

// The 8-bit codes of a PNG as RGBA (libpng's simplified API: straight alpha, no gamma change
// for an sRGB file), and its size.
inline std::vector<uint8_t> png_rgba_codes(const std::filesystem::path& path, int& w, int& h) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error(path.string() + ": " + image.message);
  image.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> codes(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, codes.data(), 0, nullptr))
    throw std::runtime_error(path.string() + ": " + image.message);
  w = static_cast<int>(image.width), h = static_cast<int>(image.height);
  return codes;
}

// Writes raw codes with libpng's classic API: any colour type and depth (8 or 16; 16-bit
// codes are given as values 0..65535), optionally interlaced, optionally with a palette
// (color_type PNG_COLOR_TYPE_PALETTE: codes are indices) and tRNS.
struct RawPng {
  int width = 0, height = 0, bit_depth = 8, color_type = PNG_COLOR_TYPE_RGB;
  bool interlaced = false;
  std::vector<unsigned> codes;          // width * height * channels
  std::vector<png_color> palette;       // for PNG_COLOR_TYPE_PALETTE
  std::vector<png_byte> palette_alpha;  // tRNS for a palette
  double gamma = 0;                     // gAMA (file gamma, e.g. 1.0 = linear); 0: none
  bool srgb = false;                    // an sRGB chunk
};

inline void write_raw_png(const std::filesystem::path& path, const RawPng& p) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create " + path.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("libpng failed writing " + path.string());
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, p.width, p.height, p.bit_depth, p.color_type,
               p.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!p.palette.empty()) png_set_PLTE(png, info, p.palette.data(), int(p.palette.size()));
  if (!p.palette_alpha.empty())
    png_set_tRNS(png, info, p.palette_alpha.data(), int(p.palette_alpha.size()), nullptr);
  if (p.gamma > 0) png_set_gAMA(png, info, p.gamma);
  if (p.srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  const int channels = png_get_channels(png, info);
  const std::size_t row = std::size_t(p.width) * channels * (p.bit_depth == 16 ? 2 : 1);
  std::vector<png_byte> data(row * p.height);
  std::vector<png_bytep> rows(p.height);
  for (int y = 0; y < p.height; ++y) {
    rows[y] = data.data() + y * row;
    for (int i = 0; i < p.width * channels; ++i) {
      const unsigned v = p.codes[std::size_t(y) * p.width * channels + i];
      if (p.bit_depth == 16) {
        rows[y][2 * i] = png_byte(v >> 8), rows[y][2 * i + 1] = png_byte(v & 0xff);
      } else {
        rows[y][i] = png_byte(v);
      }
    }
  }
  png_set_packing(png);  // bit depths below 8: one sample per byte in, packed on the way out
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

}  // namespace glint::test
