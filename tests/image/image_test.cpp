// Tests for the image module: EXR/PNG writing, reading, atomicity, textures, heat maps.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "glint/core/error.h"
#include "glint/image/heat_map.h"
#include "glint/image/image.h"
#include "glint/image/load_texture.h"
#include "glint/image/read_image.h"
#include "glint/image/srgb.h"
#include "glint/image/write_image.h"
#include "support/image_files.h"

namespace fs = std::filesystem;
using glint::image::Image;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "image";
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// glint's temporaries for p in p's directory (".NAME.glint-tmp-PID-N", core/atomic_file.h).
int temp_files_beside(const fs::path& p) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind("." + p.filename().string() + ".glint-tmp-", 0) == 0)
      ++n;
  return n;
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// Writes raw 8-bit data with libpng (a PNG with straight alpha, as PNG defines).
void write_png_codes(const fs::path& p, int w, int h, int nc, const std::vector<uint8_t>& codes) {
  glint::test::RawPng png;
  png.width = w, png.height = h;
  png.color_type = nc == 1   ? PNG_COLOR_TYPE_GRAY
                   : nc == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                   : nc == 3 ? PNG_COLOR_TYPE_RGB
                             : PNG_COLOR_TYPE_RGB_ALPHA;
  png.codes.assign(codes.begin(), codes.end());
  glint::test::write_raw_png(p, png);
}

}  // namespace

TEST_CASE("EXR round trip is bit-exact float32 and keeps channel names") {
  // Deliberately unsorted names: EXR stores them sorted, the reader must not lose any.
  Image img(5, 3, {"Z", "R", "G", "B", "A", "N.x", "N.y", "N.z"});
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<float>(std::sin(double(i) * 1.37) * 1e3) + 1e-7f * float(i);
  img.at(0, 0, 0) = std::numeric_limits<float>::denorm_min();  // a value half would lose
  img.at(1, 0, 0) = 65520.0f * 4;                              // beyond half's range
  const fs::path p = scratch("roundtrip.exr");
  glint::image::write_exr(p, img);
  const Image back = glint::image::read_image(p);
  REQUIRE(back.width == 5);
  REQUIRE(back.height == 3);
  REQUIRE(back.channel_count() == img.channel_count());
  for (int c = 0; c < img.channel_count(); ++c) {
    const int k = back.channel_index(img.channels[c]);
    REQUIRE_MESSAGE(k >= 0, img.channels[c]);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) CHECK(bits(back.at(x, y, k)) == bits(img.at(x, y, c)));
  }

  // The file itself: float channels, ZIP compression.
  const glint::test::ExrFacts facts = glint::test::exr_facts(p);
  CHECK(facts.compression == Imf::ZIP_COMPRESSION);
  CHECK(!facts.tiled);
  REQUIRE(facts.types.size() == img.channels.size());
  for (const Imf::PixelType t : facts.types) CHECK(t == Imf::FLOAT);
}

TEST_CASE("EXR: row 0 is the top row") {
  Image img(1, 2, {"Y"});
  img.at(0, 0, 0) = 1.0f;
  const fs::path p = scratch("rows.exr");
  glint::image::write_exr(p, img);
  const std::vector<float> y = glint::test::exr_channel(p, "Y");
  REQUIRE(y.size() == 2);
  CHECK(y[0] == 1.0f);  // the file's first scanline
}

TEST_CASE("sRGB encoding of known linear values") {
  CHECK(glint::image::srgb8_from_linear(0.0f) == 0);
  CHECK(glint::image::srgb8_from_linear(-1.0f) == 0);
  // At the break 12.92 * 0.0031308 = 0.04045 -> 10.31 -> 10.
  CHECK(glint::image::srgb8_from_linear(0.0031308f) == 10);
  CHECK(glint::image::srgb_encode(0.0031308) == doctest::Approx(0.040449936).epsilon(1e-8));
  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 -> 188 (a 2.2 gamma would give 186).
  CHECK(glint::image::srgb8_from_linear(0.5f) == 188);
  CHECK(glint::image::srgb8_from_linear(1.0f) == 255);
  CHECK(glint::image::srgb8_from_linear(7.5f) == 255);
  CHECK(glint::image::srgb_decode(glint::image::srgb_encode(0.2)) ==
        doctest::Approx(0.2).epsilon(1e-12));
  CHECK(glint::image::srgb_decode(0.04045) == doctest::Approx(0.0031308).epsilon(1e-6));
}

TEST_CASE("PNG: sRGB-encoded R,G,B, alpha only quantised") {
  Image img(5, 1, {"R", "G", "B", "A"});
  const float linear[5] = {0.0f, 0.0031308f, 0.5f, 1.0f, 3.0f};
  const uint8_t want[5] = {0, 10, 188, 255, 255};
  for (int x = 0; x < 5; ++x) {
    img.at(x, 0, 0) = img.at(x, 0, 1) = img.at(x, 0, 2) = linear[x];
    img.at(x, 0, 3) = 0.5f;  // alpha: 127.5 -> 128, not sRGB-encoded (that would be 188)
  }
  img.at(4, 0, 1) = 0.5f;
  const fs::path p = scratch("srgb.png");
  glint::image::write_png(p, img);
  const glint::image::Image back = glint::image::read_image(p);  // stored as 8-bit RGBA
  REQUIRE(back.channel_count() == 4);
  int w = 0, h = 0;
  const std::vector<uint8_t> codes = glint::test::png_rgba_codes(p, w, h);
  REQUIRE(codes.size() == 5 * 4);
  for (int x = 0; x < 5; ++x) {
    CHECK(codes[x * 4 + 0] == want[x]);
    CHECK(codes[x * 4 + 2] == want[x]);
    CHECK(codes[x * 4 + 3] == 128);
  }
  CHECK(codes[4 * 4 + 1] == 188);
}

TEST_CASE("PNG: display encoding and grey, channels found by name") {
  Image img(1, 1, {"B", "G", "R"});  // out of order on purpose
  img.at(0, 0, 0) = 0.5f, img.at(0, 0, 1) = 0.25f, img.at(0, 0, 2) = 1.0f;
  const fs::path p = scratch("display.png");
  glint::image::write_png(p, img, glint::image::PngEncoding::kDisplay);
  const Image back = glint::image::read_image(p);
  REQUIRE(back.channel_count() == 3);
  CHECK(back.at(0, 0, 0) == doctest::Approx(255 / 255.0));  // R first in the PNG
  CHECK(back.at(0, 0, 1) == doctest::Approx(64 / 255.0));   // 0.25 * 255 = 63.75 -> 64
  CHECK(back.at(0, 0, 2) == doctest::Approx(128 / 255.0));  // 127.5 -> 128
  Image two(1, 1, {"X", "Y"});
  CHECK_THROWS_AS(glint::image::write_png(scratch("bad.png"), two), std::invalid_argument);
}

TEST_CASE("Writers refuse NaN/Inf and leave an existing file untouched, no temp file") {
  const fs::path p = scratch("keep.exr");
  Image good(2, 2, {"R", "G", "B"});
  good.at(1, 1, 2) = 0.75f;
  glint::image::write_exr(p, good);
  const std::string before = slurp(p);
  Image bad = good;
  bad.at(1, 0, 1) = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH_AS(glint::image::write_exr(p, bad), doctest::Contains("pixel (1, 0) channel G"),
                       std::invalid_argument);
  bad.at(1, 0, 1) = std::numeric_limits<float>::infinity();
  CHECK_THROWS_AS(glint::image::write_png(p, bad), std::invalid_argument);
  Image inconsistent = good;
  inconsistent.pixels.pop_back();
  CHECK_THROWS_AS(glint::image::write_exr(p, inconsistent), std::invalid_argument);
  CHECK(slurp(p) == before);
  CHECK(temp_files_beside(p) == 0);
}

TEST_CASE("A write that fails inside the file library leaves the target unchanged, no temp file") {
  // Tests run as root, so permissions cannot make a directory unwritable: make the target's
  // parent a regular file instead, so nothing can be created.
  const fs::path blocker = scratch("not-a-dir");
  { std::ofstream(blocker) << "x"; }
  Image img(1, 1, {"R", "G", "B"});
  CHECK_THROWS(glint::image::write_exr(blocker / "out.exr", img));
  CHECK(slurp(blocker) == "x");

  // One that fails after the temporary is complete: the target is a non-empty directory,
  // so the final rename fails; the temporary must be cleaned up.
  const fs::path dir_target = scratch("dir-target.png");
  fs::create_directories(dir_target / "child");
  CHECK_THROWS(glint::image::write_png(dir_target, img));
  CHECK(fs::is_directory(dir_target / "child"));
  CHECK(temp_files_beside(dir_target) == 0);
}

TEST_CASE("read_image: missing and non-image files are InputErrors naming the file") {
  CHECK_THROWS_WITH_AS(glint::image::read_image(scratch("does-not-exist.exr")),
                       doctest::Contains("does-not-exist.exr: no such file"), glint::InputError);
  const fs::path junk = scratch("junk.exr");
  { std::ofstream(junk) << "this is not an EXR"; }
  CHECK_THROWS_AS(glint::image::read_image(junk), glint::InputError);
  CHECK_THROWS_AS(glint::image::load_texture(junk), glint::InputError);
}

TEST_CASE("load_texture: 8-bit PNG is sRGB-decoded and straight alpha premultiplied") {
  const fs::path p = scratch("tex-rgba.png");
  // texel 0: sRGB 188 (linear ~0.5029), alpha 255; texel 1: 255 with alpha 51 (0.2)
  write_png_codes(p, 2, 1, 4, {188, 188, 188, 255, 255, 0, 255, 51});
  const glint::raster::Texture t = glint::image::load_texture(p);
  REQUIRE(t.width == 2);
  REQUIRE(t.height == 1);
  CHECK(t.texels[0].r == doctest::Approx(glint::image::srgb_decode(188 / 255.0)).epsilon(1e-6));
  CHECK(t.texels[0].r == doctest::Approx(0.5029).epsilon(1e-3));
  CHECK(t.texels[0].a == 1.0f);
  CHECK(t.texels[1].r == doctest::Approx(0.2).epsilon(1e-6));  // 1.0 * alpha
  CHECK(t.texels[1].g == 0.0f);
  CHECK(t.texels[1].a == doctest::Approx(0.2).epsilon(1e-6));
}

TEST_CASE("load_texture: grey, grey+alpha and RGB PNGs") {
  const fs::path g = scratch("tex-grey.png");
  write_png_codes(g, 1, 1, 1, {255});
  auto t = glint::image::load_texture(g);
  CHECK(t.texels[0] == glm::vec4(1, 1, 1, 1));
  const fs::path ga = scratch("tex-grey-alpha.png");
  write_png_codes(ga, 1, 1, 2, {255, 128});
  t = glint::image::load_texture(ga);
  CHECK(t.texels[0].r == doctest::Approx(128 / 255.0));
  CHECK(t.texels[0].b == doctest::Approx(128 / 255.0));
  CHECK(t.texels[0].a == doctest::Approx(128 / 255.0));
  const fs::path rgb = scratch("tex-rgb.png");
  write_png_codes(rgb, 1, 2, 3, {0, 0, 0, 255, 10, 0});  // row 0 black, row 1 red-ish
  t = glint::image::load_texture(rgb);
  CHECK(t.texels[0] == glm::vec4(0, 0, 0, 1));
  CHECK(t.texels[1].r == 1.0f);
  CHECK(t.texels[1].g == doctest::Approx(glint::image::srgb_decode(10 / 255.0)));
  CHECK(t.texels[1].a == 1.0f);
}

TEST_CASE("load_texture: float EXR is linear and already premultiplied") {
  Image img(1, 1, {"R", "G", "B", "A"});
  img.at(0, 0, 0) = 0.25f, img.at(0, 0, 1) = 2.0f, img.at(0, 0, 2) = 0.0f, img.at(0, 0, 3) = 0.5f;
  const fs::path p = scratch("tex.exr");
  glint::image::write_exr(p, img);
  const auto t = glint::image::load_texture(p);
  CHECK(t.texels[0] == glm::vec4(0.25f, 2.0f, 0.0f, 0.5f));
}

TEST_CASE("load_texture: a NaN texel is an InputError naming file and texel") {
  // write_exr refuses NaN, so write this one with OpenEXR directly.
  const fs::path p = scratch("tex-nan.exr");
  Image img(3, 2, {"R", "G", "B"});
  for (float& v : img.pixels) v = 0.5f;
  img.at(2, 1, 1) = std::numeric_limits<float>::quiet_NaN();  // texel (2, 1), G
  glint::test::write_raw_exr(p, img);
  CHECK_THROWS_WITH_AS(glint::image::load_texture(p),
                       doctest::Contains("tex-nan.exr: texel (2, 1) channel G"), glint::InputError);
}

TEST_CASE("heat_map: 0 is the map's bottom, scale its top, monotone luminance") {
  const std::vector<float> v = {0.0f, 0.5f, 1.0f, 2.0f};
  const Image h = glint::image::heat_map(v, 4, 1, 1.0);
  REQUIRE(h.channels == std::vector<std::string>{"R", "G", "B"});
  auto lum = [&](int x) { return h.at(x, 0, 0) + h.at(x, 0, 1) + h.at(x, 0, 2); };
  CHECK(lum(0) < 0.05f);  // inferno starts black
  CHECK(lum(0) < lum(1));
  CHECK(lum(1) < lum(2));
  CHECK(lum(2) == lum(3));  // clamped at the scale
  const Image half = glint::image::heat_map(v, 4, 1, 2.0);
  CHECK(half.at(3, 0, 0) == h.at(2, 0, 0));
}
