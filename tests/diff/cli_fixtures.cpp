// The image files tests/cli/diff.cmake runs `glint diff` on. Registered there as a CTest
// fixture (FIXTURES_SETUP); as an ordinary test case it only checks that they were written.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "glint/core/atomic_file.h"
#include "glint/image/write_image.h"
#include "support/image_files.h"

namespace fs = std::filesystem;
using glint::image::Image;

namespace {

// write_exr refuses NaN and Inf, as it should; the fixtures need them, so write raw.
void write_raw_exr(const fs::path& path, const Image& img) {
  glint::write_atomically(path,
                          [&](const fs::path& temp) { glint::test::write_raw_exr(temp, img); });
}

Image gradient(std::vector<std::string> channels, int w = 4, int h = 4) {
  Image img(w, h, std::move(channels));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < img.channel_count(); ++c)
        img.at(x, y, c) = 0.1f + 0.05f * float(x) + 0.1f * float(y) + 0.02f * float(c);
  return img;
}

}  // namespace

TEST_CASE("write the glint diff CLI fixture images") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "diff-cli";
  fs::create_directories(dir);
  const Image ref = gradient({"R", "G", "B"});
  write_raw_exr(dir / "ref.exr", ref);
  write_raw_exr(dir / "same.exr", ref);
  Image one = ref;
  one.at(2, 1, 1) += 0.1f;
  write_raw_exr(dir / "one-pixel.exr", one);
  Image slight = ref;
  for (auto& v : slight.pixels) v += 1e-4f;
  write_raw_exr(dir / "slight.exr", slight);
  Image nan = ref;
  nan.at(3, 0, 0) = std::numeric_limits<float>::quiet_NaN();
  write_raw_exr(dir / "nan.exr", nan);
  write_raw_exr(dir / "nan-same.exr", nan);
  Image inf = ref;
  inf.at(0, 3, 2) = std::numeric_limits<float>::infinity();
  write_raw_exr(dir / "inf.exr", inf);
  write_raw_exr(dir / "size.exr", gradient({"R", "G", "B"}, 4, 5));
  write_raw_exr(dir / "xyz.exr", gradient({"X", "Y", "Z"}));
  write_raw_exr(dir / "rgba.exr", gradient({"R", "G", "B", "A"}));
  glint::write_text_atomically(dir / "junk.exr", "not an image\n");

  // FLIP (tests/cli/diff.cmake, "diff-flip-*"): an sRGB pair, one with a bright 3 x 3 square;
  // a linear pair on a black background (more than half black: the exposure fallback), the
  // second with its lit part 10 % brighter; and the first with a NaN.
  Image flip_a(64, 48, {"R", "G", "B"});
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      flip_a.at(x, y, 0) = 0.2f + 0.01f * float(x);
      flip_a.at(x, y, 1) = 0.3f + 0.01f * float(y);
      flip_a.at(x, y, 2) = 0.4f;
    }
  Image flip_b = flip_a;
  for (int y = 20; y < 23; ++y)
    for (int x = 30; x < 33; ++x)
      for (int c = 0; c < 3; ++c) flip_b.at(x, y, c) = 1.0f;
  glint::image::write_png(dir / "flip-a.png", flip_a);
  glint::image::write_png(dir / "flip-b.png", flip_b);
  Image lit(64, 48, {"R", "G", "B", "A"});
  for (int y = 10; y < 24; ++y)
    for (int x = 8; x < 56; ++x)
      for (int c = 0; c < 4; ++c) lit.at(x, y, c) = c == 3 ? 1.0f : 0.5f + 0.02f * float(x % 7);
  write_raw_exr(dir / "flip-lit.exr", lit);
  Image brighter = lit;
  for (int y = 10; y < 24; ++y)
    for (int x = 8; x < 56; ++x)
      for (int c = 0; c < 3; ++c) brighter.at(x, y, c) *= 1.1f;
  write_raw_exr(dir / "flip-brighter.exr", brighter);
  Image lit_nan = lit;
  lit_nan.at(5, 7, 1) = std::numeric_limits<float>::quiet_NaN();
  write_raw_exr(dir / "flip-nan.exr", lit_nan);
  for (const char* f : {"ref.exr", "nan.exr", "inf.exr", "size.exr", "xyz.exr", "junk.exr"})
    CHECK(fs::exists(dir / f));
}
