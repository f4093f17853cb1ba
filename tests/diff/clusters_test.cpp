// 8-connected components of failing pixels, the over-threshold mask and per-channel figures.
#include <doctest/doctest.h>

#include <limits>

#include "glint/diff/clusters.h"

using namespace glint;

namespace {

std::vector<uint8_t> mask_of(const std::vector<std::string>& rows) {
  std::vector<uint8_t> m;
  for (const auto& r : rows)
    for (char ch : r) m.push_back(ch == '#');
  return m;
}

}  // namespace

TEST_CASE("clusters: a diagonal line is one component, separate pixels are not") {
  const auto m = mask_of({"#.....", ".#...#", "..#...", "...#..", "......"});
  const diff::ClusterSummary s = diff::find_clusters(m, 6, 5);
  CHECK(s.components == 2);
  CHECK(s.set_pixels == 5);
  CHECK(s.largest.pixels == 4);  // the diagonal: 8-connected, corner to corner
  CHECK(s.largest.x0 == 0);
  CHECK(s.largest.y0 == 0);
  CHECK(s.largest.x1 == 3);
  CHECK(s.largest.y1 == 3);
}

TEST_CASE("clusters: labels, ties and an empty mask") {
  std::vector<int32_t> labels;
  const auto m = mask_of({"##..##", "......", "..#..."});
  const auto all = diff::label_clusters(m, 6, 3, &labels);
  REQUIRE(all.size() == 3);
  CHECK(labels[0] == 0);
  CHECK(labels[4] == 1);
  CHECK(labels[2] == -1);
  CHECK(labels[2 * 6 + 2] == 2);
  const diff::ClusterSummary s = diff::find_clusters(m, 6, 3);
  CHECK(s.largest.x0 == 0);  // two of 2 pixels: the first found
  const diff::ClusterSummary none = diff::find_clusters(std::vector<uint8_t>(12, 0), 4, 3);
  CHECK(none.components == 0);
  CHECK(none.largest.pixels == 0);
  CHECK(none.largest.x0 == -1);
}

TEST_CASE("over_mask: diff's definition of over, and non-finite values are always over") {
  image::Image a(3, 1, {"R", "G"}), b(3, 1, {"G", "R"});  // matched by name, not index
  a.at(0, 0, 0) = 1.0f, b.at(0, 0, 1) = 1.0f + 2e-3f;     // R off by 2e-3
  a.at(1, 0, 1) = 0.5f, b.at(1, 0, 0) = 0.5f + 5e-4f;     // G off by 5e-4
  a.at(2, 0, 0) = std::numeric_limits<float>::quiet_NaN(), b.at(2, 0, 1) = 0;
  const auto m = diff::over_mask(a, b, {"R", "G"}, 1e-3, 0);
  CHECK(m == std::vector<uint8_t>{1, 0, 1});
  const auto rel =
      diff::over_mask(a, b, {"R", "G"}, 1e-3, 0.01);  // 2e-3 is 0.2 % relative: not over
  CHECK(rel == std::vector<uint8_t>{0, 0, 1});
  const auto stats = diff::channel_stats(a, b, {"R", "G"});
  REQUIRE(stats.size() == 2);
  CHECK(stats[0].nonfinite == 1);
  CHECK(stats[0].max_x == 0);
  CHECK(stats[1].max_x == 1);
  CHECK(stats[1].max_error == doctest::Approx(5e-4).epsilon(1e-3));
}
