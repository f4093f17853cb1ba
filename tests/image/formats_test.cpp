// Tests for the image module's own readers (OpenEXR, libpng) and the OpenImageIO module:
// every PNG and EXR variant reads as OpenImageIO 2.4 read it (values to the bit, channel
// names and order, the facts textures use), and each bad file is refused with its reason.
#include <doctest/doctest.h>

#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <zlib.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "glint/core/error.h"
#include "glint/image/load_texture.h"
#include "glint/image/read_image.h"
#include "glint/image/write_image.h"
#include "image/image_file.h"
#include "support/image_files.h"

namespace fs = std::filesystem;
using glint::InputError;
using glint::image::Image;
using glint::image::detail::ReadResult;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "image-formats";
  fs::create_directories(dir);
  return dir / name;
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// `path` read by glint's own reader and by the OpenImageIO module: the same image, bit for bit.
void check_same_as_oiio(const fs::path& path) {
  INFO(path.string());
  const ReadResult own = glint::image::detail::read_any(path);
  const ReadResult oiio =
      glint::image::detail::read_with_oiio(path, glint::image::detail::inspect_image_file(path));
  REQUIRE(own.image.width == oiio.image.width);
  REQUIRE(own.image.height == oiio.image.height);
  REQUIRE(own.image.channels == oiio.image.channels);  // names and order
  REQUIRE(own.image.pixels.size() == oiio.image.pixels.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < own.image.pixels.size(); ++i)
    differ += bits(own.image.pixels[i]) != bits(oiio.image.pixels[i]);
  CHECK(differ == 0);
  CHECK(own.is_float == oiio.is_float);
  CHECK(own.declared_linear == oiio.declared_linear);
  if (own.image.channel_index("A") >= 0) CHECK(own.straight_alpha == oiio.straight_alpha);
}

glint::test::RawPng raw_png(int w, int h, int color_type, int depth, int channels) {
  glint::test::RawPng p;
  p.width = w, p.height = h, p.color_type = color_type, p.bit_depth = depth;
  const unsigned top = (1u << depth) - 1;
  for (int i = 0; i < w * h * channels; ++i) p.codes.push_back((i * 2654435761u >> 7) % (top + 1));
  return p;
}

// One chunk: length, type, data, CRC (over type and data).
std::string png_chunk(const char* type, const std::string& data) {
  std::string c;
  const uint32_t n = static_cast<uint32_t>(data.size());
  for (int s = 24; s >= 0; s -= 8) c += char((n >> s) & 0xff);
  c += std::string(type, 4) + data;
  uint32_t crc = crc32(0, reinterpret_cast<const Bytef*>(c.data() + 4), uInt(4 + data.size()));
  for (int s = 24; s >= 0; s -= 8) c += char((crc >> s) & 0xff);
  return c;
}

// A PNG of a few dozen bytes whose IHDR claims width x height RGB pixels.
std::string tiny_png_claiming(uint32_t width, uint32_t height) {
  std::string ihdr;
  for (uint32_t v : {width, height})
    for (int s = 24; s >= 0; s -= 8) ihdr += char((v >> s) & 0xff);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no interlace
  // A zlib stream of four zero bytes (not even one row's worth).
  const std::string idat("\x78\x9c\x63\x60\x60\x60\x00\x00\x00\x04\x00\x01", 12);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", idat) +
         png_chunk("IEND", "");
}

Image sample_image(int w, int h, std::vector<std::string> channels) {
  Image img(w, h, std::move(channels));
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<float>(std::sin(double(i) * 0.731) * 3.0);
  return img;
}

}  // namespace

TEST_CASE("PNG variants read as OpenImageIO reads them") {
  using glint::test::write_raw_png;
  struct Variant {
    const char* name;
    glint::test::RawPng png;
  };
  std::vector<Variant> v = {
      {"grey8", raw_png(7, 5, PNG_COLOR_TYPE_GRAY, 8, 1)},
      {"grey1", raw_png(9, 3, PNG_COLOR_TYPE_GRAY, 1, 1)},
      {"grey4", raw_png(9, 3, PNG_COLOR_TYPE_GRAY, 4, 1)},
      {"grey16", raw_png(7, 5, PNG_COLOR_TYPE_GRAY, 16, 1)},
      {"grey-alpha8", raw_png(7, 5, PNG_COLOR_TYPE_GRAY_ALPHA, 8, 2)},
      {"grey-alpha16", raw_png(7, 5, PNG_COLOR_TYPE_GRAY_ALPHA, 16, 2)},
      {"rgb8", raw_png(7, 5, PNG_COLOR_TYPE_RGB, 8, 3)},
      {"rgb16", raw_png(7, 5, PNG_COLOR_TYPE_RGB, 16, 3)},
      {"rgba8", raw_png(7, 5, PNG_COLOR_TYPE_RGB_ALPHA, 8, 4)},
      {"rgba16", raw_png(7, 5, PNG_COLOR_TYPE_RGB_ALPHA, 16, 4)},
      {"palette", raw_png(7, 5, PNG_COLOR_TYPE_PALETTE, 4, 1)},
      {"palette-trns", raw_png(7, 5, PNG_COLOR_TYPE_PALETTE, 8, 1)},
      {"interlaced", raw_png(13, 11, PNG_COLOR_TYPE_RGB_ALPHA, 8, 4)},
      {"linear", raw_png(4, 4, PNG_COLOR_TYPE_RGB, 8, 3)},
      {"gamma22", raw_png(4, 4, PNG_COLOR_TYPE_RGB, 8, 3)},
  };
  for (auto& [name, png] : v) {
    if (png.color_type == PNG_COLOR_TYPE_PALETTE) {
      for (int i = 0; i < 256; ++i)
        png.palette.push_back({png_byte(i * 7), png_byte(255 - i), png_byte(i * 3)});
      if (png.bit_depth == 4) png.palette.resize(16);
      for (unsigned& c : png.codes) c %= png.palette.size();
    }
    if (std::string(name) == "palette-trns")
      for (int i = 0; i < 40; ++i) png.palette_alpha.push_back(png_byte(i * 6));
    png.interlaced = std::string(name) == "interlaced";
    if (std::string(name) == "linear") png.gamma = 1.0;
    if (std::string(name) == "gamma22") png.gamma = 1 / 2.2;
    const fs::path p = scratch(std::string(name) + ".png");
    write_raw_png(p, png);
    check_same_as_oiio(p);
  }
  // glint's own PNGs, too.
  const fs::path own = scratch("written.png");
  glint::image::write_png(own, sample_image(6, 4, {"R", "G", "B", "A"}));
  check_same_as_oiio(own);
}

TEST_CASE("EXR variants read as OpenImageIO reads them: channel order, half, tiles") {
  using glint::test::write_raw_exr;
  // glint's AOV names, a layer with X/Y/Z, lower case, and names after the reserved ones.
  const Image aov = sample_image(9, 7,
                                 {"R", "G", "B", "A", "Z", "N.x", "N.y", "N.z", "mask", "highlight",
                                  "diffuse.R", "diffuse.g", "P.X", "P.Z", "u"});
  write_raw_exr(scratch("float-zip.exr"), aov);
  check_same_as_oiio(scratch("float-zip.exr"));
  write_raw_exr(scratch("half-piz.exr"), aov, Imf::PIZ_COMPRESSION, Imf::HALF);
  check_same_as_oiio(scratch("half-piz.exr"));
  write_raw_exr(scratch("tiled-rle.exr"), aov, Imf::RLE_COMPRESSION, Imf::FLOAT, 4);
  check_same_as_oiio(scratch("tiled-rle.exr"));
  write_raw_exr(scratch("none.exr"), sample_image(3, 2, {"Y"}), Imf::NO_COMPRESSION);
  check_same_as_oiio(scratch("none.exr"));
  glint::image::write_exr(scratch("written.exr"), aov);
  check_same_as_oiio(scratch("written.exr"));
}

// Every channel layout a port writes (1 to 4 channels), every pixel type (half, float, 32-bit
// unsigned integer) and every compression, scanline and tiled: each read by glint's C-core
// reader as OpenImageIO reads it, values to the bit, channels named and ordered alike. The
// image is 37 x 21 (tiles of 8: partial edge tiles; 16- and 32-line chunks partly filled).
// OpenEXR 3.1.5's core read half RGBA files (stored A, B, G, R) with their channels reversed
// when asked for interleaved float rows (issue 24); this is the case that failed.
TEST_CASE("EXR: 1-4 channels, half/float/uint, scanline and tiled, every compression, as OIIO") {
  using glint::test::write_raw_exr;
  const std::vector<std::vector<std::string>> layouts = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  const std::vector<std::pair<const char*, Imf::PixelType>> types = {
      {"half", Imf::HALF}, {"float", Imf::FLOAT}, {"uint", Imf::UINT}};
  const std::vector<std::pair<const char*, Imf::Compression>> compressions = {
      {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},
      {"zips", Imf::ZIPS_COMPRESSION}, {"zip", Imf::ZIP_COMPRESSION},
      {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
      {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION},
      {"dwaa", Imf::DWAA_COMPRESSION}, {"dwab", Imf::DWAB_COMPRESSION}};
  int files = 0;
  for (const auto& channels : layouts)
    for (const auto& [type_name, type] : types)
      for (const auto& [compression_name, compression] : compressions)
        for (const int tile : {0, 8}) {
          // Distinct values per channel, so that a swap of two channels cannot pass.
          Image img(37, 21, channels);
          for (std::size_t i = 0; i < img.pixels.size(); ++i)
            img.pixels[i] = float(i % channels.size() + 1) * 0.25f +
                            static_cast<float>(std::sin(double(i) * 0.37)) * 0.125f;
          const fs::path p = scratch("matrix-" + std::to_string(channels.size()) + "-" + type_name +
                                     "-" + compression_name + (tile ? "-tiled" : "") + ".exr");
          write_raw_exr(p, img, compression, type, tile);
          check_same_as_oiio(p);
          ++files;
        }
  CHECK(files == 240);
}

// The issue's case, by value: half RGBA (0.25, 0.5, 0.75, 1) reads as R 0.25, A 1.
TEST_CASE("EXR: half RGBA is read by channel name, not in storage order") {
  Image img(4, 4, {"R", "G", "B", "A"});
  for (std::size_t i = 0; i < img.pixels.size(); i += 4)
    img.pixels[i] = 0.25f, img.pixels[i + 1] = 0.5f, img.pixels[i + 2] = 0.75f,
    img.pixels[i + 3] = 1.0f;
  glint::test::write_raw_exr(scratch("h4.exr"), img, Imf::ZIP_COMPRESSION, Imf::HALF);
  const Image back = glint::image::read_image(scratch("h4.exr"));
  REQUIRE(back.channels == img.channels);
  CHECK(back.pixels == img.pixels);
}

// The C core's tile path: edge tiles, a data window off the origin, and mip levels (only
// level 0, the full image, is read; the smaller levels hold other values).
TEST_CASE("EXR: a tiled file with mip levels and a data window off the origin reads level 0") {
  const Image img = sample_image(11, 6, {"R", "G", "B", "A"});
  const fs::path p = scratch("tiled-mip-window.exr");
  {
    const Imath::Box2i dw(Imath::V2i(3, -2), Imath::V2i(3 + 11 - 1, -2 + 6 - 1));
    Imf::Header header(dw, dw);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.setTileDescription(Imf::TileDescription(4, 4, Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN));
    for (const auto& c : img.channels) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    Imf::TiledOutputFile out(p.c_str(), header);
    REQUIRE(out.numLevels() > 1);
    const std::size_t nc = img.channels.size();
    for (int level = 0; level < out.numLevels(); ++level) {
      const Imath::Box2i lw = out.dataWindowForLevel(level);
      const std::size_t w = std::size_t(lw.max.x - lw.min.x + 1);
      std::vector<float> data =
          level == 0 ? img.pixels
                     : std::vector<float>(w * std::size_t(lw.max.y - lw.min.y + 1) * nc, 7.0f);
      Imf::FrameBuffer fb;
      for (std::size_t c = 0; c < nc; ++c)
        fb.insert(img.channels[c], Imf::Slice::Make(Imf::FLOAT, data.data() + c, lw,
                                                    nc * sizeof(float), w * nc * sizeof(float)));
      out.setFrameBuffer(fb);
      out.writeTiles(0, out.numXTiles(level) - 1, 0, out.numYTiles(level) - 1, level);
    }
  }
  const Image r = glint::image::read_image(p);
  REQUIRE(r.width == 11);
  REQUIRE(r.height == 6);
  REQUIRE(r.channels == img.channels);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < r.pixels.size(); ++i)
    differ += bits(r.pixels[i]) != bits(img.pixels[i]);
  CHECK(differ == 0);
  check_same_as_oiio(p);
}

// glint diff reads its two files at once; a failure must read as reading A, then B, did.
TEST_CASE("read_image_pair: both images as read_image reads them, A's error before B's") {
  const fs::path a = scratch("pair-a.exr"), b = scratch("pair-b.png");
  glint::image::write_exr(a, sample_image(5, 3, {"R", "G", "B", "A", "Z"}));
  glint::image::write_png(b, sample_image(4, 2, {"R", "G", "B"}));
  const glint::image::ImagePair pair = glint::image::read_image_pair(a, b);
  const Image ra = glint::image::read_image(a), rb = glint::image::read_image(b);
  CHECK(pair.a.channels == ra.channels);
  CHECK(pair.a.pixels == ra.pixels);
  CHECK(pair.b.channels == rb.channels);
  CHECK(pair.b.pixels == rb.pixels);
  const fs::path missing_a = scratch("pair-missing-a.exr"),
                 missing_b = scratch("pair-missing-b.exr");
  CHECK_THROWS_WITH_AS(glint::image::read_image_pair(missing_a, missing_b),
                       doctest::Contains("pair-missing-a.exr: no such file"), InputError);
  CHECK_THROWS_WITH_AS(glint::image::read_image_pair(a, missing_b),
                       doctest::Contains("pair-missing-b.exr: no such file"), InputError);
  CHECK_THROWS_WITH_AS(glint::image::read_image_pair(missing_a, b),
                       doctest::Contains("pair-missing-a.exr: no such file"), InputError);
}

TEST_CASE("PNG: 16-bit, palette and grey+alpha are read, with OpenImageIO's names") {
  glint::test::RawPng p = raw_png(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16, 2);
  p.codes = {65535, 32768, 1, 0};
  glint::test::write_raw_png(scratch("ga16.png"), p);
  Image img = glint::image::read_image(scratch("ga16.png"));
  CHECK(img.channels == std::vector<std::string>{"Y", "A"});
  CHECK(img.at(0, 0, 0) == 1.0f);
  CHECK(img.at(0, 0, 1) == 32768.0f * (1.0f / 65535.0f));
  CHECK(img.at(1, 0, 0) == 1.0f / 65535.0f);

  glint::test::RawPng pal = raw_png(2, 1, PNG_COLOR_TYPE_PALETTE, 8, 1);
  pal.palette = {{255, 0, 51}, {0, 255, 0}};
  pal.palette_alpha = {128};  // entry 0 half transparent, entry 1 opaque
  pal.codes = {0, 1};
  glint::test::write_raw_png(scratch("pal.png"), pal);
  img = glint::image::read_image(scratch("pal.png"));
  CHECK(img.channels == std::vector<std::string>{"R", "G", "B", "A"});
  CHECK(img.at(0, 0, 2) == 51.0f * (1.0f / 255.0f));
  CHECK(img.at(0, 0, 3) == 128.0f * (1.0f / 255.0f));
  CHECK(img.at(1, 0, 3) == 1.0f);
}

TEST_CASE("EXR: half channels and tiles are read exactly") {
  Image img(5, 3, {"R", "G", "B"});
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i) * 0.25f - 1.0f;
  glint::test::write_raw_exr(scratch("half.exr"), img, Imf::ZIP_COMPRESSION, Imf::HALF);
  glint::test::write_raw_exr(scratch("tiled.exr"), img, Imf::ZIP_COMPRESSION, Imf::FLOAT, 2);
  for (const char* name : {"half.exr", "tiled.exr"}) {
    const Image back = glint::image::read_image(scratch(name));
    REQUIRE(back.width == 5);
    REQUIRE(back.channels == img.channels);
    CHECK(back.pixels == img.pixels);  // quarters are exact in half
  }
}

TEST_CASE("EXR: multi-part files are refused with the reason") {
  std::vector<Imf::Header> headers(2, Imf::Header(2, 2));
  headers[0].setName("a"), headers[1].setName("b");
  for (auto& h : headers) {
    h.setType(Imf::SCANLINEIMAGE);
    h.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  }
  const fs::path p = scratch("two-parts.exr");
  {
    Imf::MultiPartOutputFile out(p.c_str(), headers.data(), 2);
    std::vector<float> y(4, 0.5f);
    for (int k = 0; k < 2; ++k) {
      Imf::OutputPart part(out, k);
      Imf::FrameBuffer fb;
      fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(y.data()), 4, 8));
      part.setFrameBuffer(fb);
      part.writePixels(2);
    }
  }
  CHECK_THROWS_WITH_AS(glint::image::read_image(p),
                       doctest::Contains("two-parts.exr: multi-part OpenEXR (2 parts)"),
                       InputError);
}

TEST_CASE("Corrupt and truncated EXR and PNG files are InputErrors naming the file") {
  // A valid file cut in half, and one with its signature but garbage after it.
  glint::image::write_exr(scratch("whole.exr"), sample_image(64, 64, {"R", "G", "B"}));
  const std::string exr = read_bytes(scratch("whole.exr"));
  write_bytes(scratch("cut.exr"), exr.substr(0, exr.size() / 2));
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("cut.exr")),
                       doctest::Contains("cut.exr: corrupt OpenEXR"), InputError);
  write_bytes(scratch("garbage.exr"), std::string("\x76\x2f\x31\x01", 4) + std::string(200, 'x'));
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("garbage.exr")),
                       doctest::Contains("garbage.exr: corrupt OpenEXR"), InputError);

  glint::image::write_png(scratch("whole.png"), sample_image(64, 64, {"R", "G", "B"}));
  const std::string png = read_bytes(scratch("whole.png"));
  write_bytes(scratch("cut.png"), png.substr(0, png.size() / 2));
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("cut.png")),
                       doctest::Contains("cut.png: corrupt PNG"), InputError);
  std::string bad_crc = png;
  bad_crc[29] ^= 0x55;  // IHDR's CRC
  write_bytes(scratch("crc.png"), bad_crc);
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("crc.png")),
                       doctest::Contains("crc.png: corrupt PNG"), InputError);
  // A name that promises PNG on content that is not: refused without OpenImageIO.
  write_bytes(scratch("text.png"), "just text");
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("text.png")),
                       doctest::Contains("text.png: not a PNG file"), InputError);
}

TEST_CASE("Declared sizes are checked before allocating: budget and file size") {
  const fs::path huge = scratch("claims-20000.png");
  write_bytes(huge, tiny_png_claiming(20000, 20000));
  CHECK(fs::file_size(huge) == 69);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(glint::image::read_image(huge),
                       doctest::Contains("claims-20000.png: PNG declares 20000x20000 pixels of 3 "
                                         "channels, over glint's image memory budget"),
                       InputError);
  // Within the budget, but no 69-byte file can hold 8000 x 8000 pixels.
  const fs::path big = scratch("claims-8000.png");
  write_bytes(big, tiny_png_claiming(8000, 8000));
  CHECK_THROWS_WITH_AS(glint::image::read_image(big),
                       doctest::Contains("but the file holds only 69 bytes: truncated or corrupt"),
                       InputError);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
}

namespace {

// A scanline EXR header (one half channel "Y", the given compression, OpenEXR's codes: 4 PIZ,
// 8 DWAA) for a w x h data window, followed by `tail` where the offset table would be.
std::string exr_header_claiming(int w, int h, char compression, const std::string& tail) {
  std::string out;
  const auto i32 = [&](int32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  const auto attr = [&](const std::string& name, const std::string& type, int32_t size) {
    out += name + '\0' + type + '\0';
    i32(size);
  };
  i32(20000630), i32(2);
  attr("channels", "chlist", 19);  // one entry and the list's terminating NUL
  out += std::string("Y\0", 2);
  i32(1), i32(0), i32(1), i32(1);  // HALF, pLinear and reserved, x and y sampling
  out += '\0';
  attr("compression", "compression", 1);
  out += compression;
  for (const char* window : {"dataWindow", "displayWindow"}) {
    attr(window, "box2i", 16);
    i32(0), i32(0), i32(w - 1), i32(h - 1);
  }
  attr("lineOrder", "lineOrder", 1);
  out += '\0';
  const float one = 1, zero = 0;
  attr("pixelAspectRatio", "float", 4);
  out.append(reinterpret_cast<const char*>(&one), 4);
  attr("screenWindowCenter", "v2f", 8);
  out.append(reinterpret_cast<const char*>(&zero), 4)
      .append(reinterpret_cast<const char*>(&zero), 4);
  attr("screenWindowWidth", "float", 4);
  out.append(reinterpret_cast<const char*>(&one), 4);
  return out + '\0' + tail;
}

long max_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

TEST_CASE("EXR: claims a file cannot back are refused before allocating, in bounded time") {
  const long rss_before = max_rss_kib();
  const auto t0 = std::chrono::steady_clock::now();
  // PIZ has no ratio bound, so 1 x 2^28 halves pass the budget and the ratio check; its
  // 8388608 chunks (32 lines each) need a 64 MiB offset table that 341 bytes cannot hold.
  const fs::path tall = scratch("piz-1x2e28.exr");
  write_bytes(tall, exr_header_claiming(1, 1 << 28, 4, std::string(64, '\0')));
  CHECK(fs::file_size(tall) == 341);
  CHECK_THROWS_WITH_AS(glint::image::read_image(tall),
                       doctest::Contains("piz-1x2e28.exr: OpenEXR declares 8388608 chunks of "
                                         "pixel data (1x268435456 pixels) but the file holds only "
                                         "341 bytes"),
                       InputError);
  // One chunk of 2^23 x 32 pixels whose table entry points at nothing: refused from the
  // table, before the image's 1 GiB is allocated.
  const fs::path wide = scratch("dwaa-wide.exr");
  write_bytes(wide, exr_header_claiming(1 << 23, 32, 8, std::string(64, '\0')));
  CHECK_THROWS_WITH_AS(glint::image::read_image(wide),
                       doctest::Contains("dwaa-wide.exr: corrupt OpenEXR: "), InputError);
  // A header whose attribute names are the file's bytes: the core's first message, printable.
  const fs::path named = scratch("bad-attribute.exr");
  write_bytes(named, std::string("\x76\x2f\x31\x01\x02\0\0\0ch\x01\n\0string\0\x13\0\0\x31", 24));
  CHECK_THROWS_WITH_AS(
      glint::image::read_image(named),
      doctest::Contains("bad-attribute.exr: corrupt OpenEXR header: Attribute 'ch\\x01\\x0a', "
                        "type 'string': Invalid size"),
      InputError);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
  CHECK(max_rss_kib() - rss_before < 64 * 1024);  // under 64 MiB more at the peak
}

TEST_CASE("Non-regular files are refused without being opened") {
  CHECK_THROWS_WITH_AS(glint::image::read_image("/dev/zero"),
                       doctest::Contains("/dev/zero: not a regular file (a character device)"),
                       InputError);
  const fs::path fifo = scratch("fifo.png");
  fs::remove(fifo);
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH_AS(glint::image::load_texture(fifo),
                       doctest::Contains("fifo.png: not a regular file (a FIFO)"), InputError);
  fs::remove(fifo);
  write_bytes(scratch("empty.exr"), "");
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("empty.exr")),
                       doctest::Contains("empty file"), InputError);
}

TEST_CASE("Other formats need the OpenImageIO module: missing or broken, a one-line error") {
  const fs::path tiff = scratch("texture.tif");
  write_bytes(tiff, std::string("II*\0", 4) + std::string(64, '\0'));
  const char* before = std::getenv("GLINT_OIIO_MODULE");
  const std::string saved = before ? before : "";
  setenv("GLINT_OIIO_MODULE", scratch("no-such-module.so").c_str(), 1);
  CHECK_THROWS_WITH_AS(
      glint::image::load_texture(tiff),
      doctest::Contains("texture.tif: reading a TIFF file needs glint's OpenImageIO module, "
                        "which is not installed"),
      InputError);
  CHECK_THROWS_WITH_AS(glint::image::read_image(tiff),
                       doctest::Contains("Debian's libopenimageio2.4"), InputError);
  write_bytes(scratch("not-a-module.so"), "not a shared library");
  setenv("GLINT_OIIO_MODULE", scratch("not-a-module.so").c_str(), 1);
  CHECK_THROWS_WITH_AS(
      glint::image::read_image(tiff),
      doctest::Contains(
          ("module, which did not load (" + scratch("not-a-module.so").string()).c_str()),
      InputError);
  if (before)
    setenv("GLINT_OIIO_MODULE", saved.c_str(), 1);
  else
    unsetenv("GLINT_OIIO_MODULE");
  try {
    glint::image::read_image(tiff);
    FAIL("a TIFF of zeros read");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.find("texture.tif: cannot read image") != std::string::npos);
  }
}
