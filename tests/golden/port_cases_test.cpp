// The port tier against the cases it must decide (issue 15): images derived by program from
// the committed goldens (never made by eye), judged by check_candidate under the shipped
// golden/port-manifest.json.
//   must FAIL: table_knot with one whole highlight region replaced by the base shading (the
//              103-pixel one), a 43-pixel region likewise, the image shifted by half a pixel,
//              one NaN, a projectors.json that lost one projector;
//   must PASS: the golden itself, 36 scattered silhouette pixels off by 0.3, a 5e-4 bias on
//              every value.
// It also writes the candidate folder the CLI tests use (tests/cli/golden.cmake).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include "glint/diff/clusters.h"
#include "glint/golden/port_check.h"
#include "glint/image/read_image.h"
#include "glint/image/write_image.h"
#include "glint/render/render_frame.h"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

namespace {

const fs::path kSource = GLINT_SOURCE_DIR;
const fs::path kGolden = kSource / "golden";

golden::GoldenManifest port_manifest() {
  return golden::load_manifest(kGolden / "port-manifest.json");
}

// table_knot rendered without its highlights: the base shading under every highlight.
image::Image base_shading(const std::string& scene_name) {
  scene::Scene scene = scene::load_scene(kSource / "scenes" / (scene_name + ".json"));
  scene.highlights.reset();
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  return render::render_frame(scene, prepared, render::FrameRequest{}, pool).image;
}

// The golden's highlight regions: 8-connected components of coverage > 0.
std::vector<diff::PixelCluster> highlight_regions(const std::string& scene,
                                                  std::vector<int32_t>* labels) {
  const image::Image coverage = image::read_image(kGolden / scene / "highlight.exr");
  std::vector<uint8_t> mask(size_t(coverage.width) * size_t(coverage.height));
  for (int y = 0; y < coverage.height; ++y)
    for (int x = 0; x < coverage.width; ++x)
      mask[size_t(y) * size_t(coverage.width) + size_t(x)] = coverage.at(x, y, 0) > 0;
  return diff::label_clusters(mask, coverage.width, coverage.height, labels);
}

// Copies every channel of `from` into `to` at the pixels of region `id`.
void replace_region(image::Image& to, const image::Image& from, const std::vector<int32_t>& labels,
                    int id) {
  for (int y = 0; y < to.height; ++y)
    for (int x = 0; x < to.width; ++x)
      if (labels[size_t(y) * size_t(to.width) + size_t(x)] == id)
        for (size_t c = 0; c < to.channels.size(); ++c)
          to.at(x, y, int(c)) = from.at(x, y, from.channel_index(to.channels[c]));
}

// table_knot's golden with its highlight region of `pixels` pixels replaced by the base
// shading (the lost-highlight case).
image::Image golden_with_region_lost(int64_t pixels) {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  std::vector<int32_t> labels;
  const auto regions = highlight_regions("table_knot", &labels);
  int id = -1;
  for (size_t i = 0; i < regions.size(); ++i)
    if (regions[i].pixels == pixels) id = int(i);
  REQUIRE_MESSAGE(id >= 0, "no highlight region of " << pixels << " pixels in table_knot");
  image::Image lost = golden;
  replace_region(lost, base_shading("table_knot"), labels, id);
  return lost;
}

// A candidate folder holding one scene (image and, when given, documents), checked.
golden::SceneCheck judge(const std::string& case_name, const std::string& scene,
                         const image::Image& image,
                         const std::map<std::string, json>& documents = {}) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-cases" / case_name;
  fs::remove_all(dir);
  fs::create_directories(dir / scene);
  image::write_exr(dir / scene / "image.exr", image);
  for (const auto& [name, doc] : documents) std::ofstream(dir / scene / name) << doc.dump(2);
  return golden::check_candidate(scene, dir, kGolden, port_manifest());
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

}  // namespace

TEST_CASE("port tier: the golden itself passes, with every document") {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  const golden::SceneCheck c =
      judge("golden", "table_knot", golden,
            {{"projectors.json", read_json(kGolden / "table_knot" / "projectors.json")},
             {"curvature.json", read_json(kGolden / "table_knot" / "curvature.json")}});
  CHECK(c.status == golden::SceneCheck::Status::kPass);
  CHECK(c.structure_checked);
  CHECK(c.not_provided.empty());
  CHECK(c.highlight_pixels > 0);
}

TEST_CASE("port tier: a lost highlight region fails (103 pixels, and 43)") {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  std::string sizes;
  for (const auto& r : highlight_regions("table_knot", nullptr))
    sizes += std::to_string(r.pixels) + " ";
  MESSAGE("table_knot highlight regions (pixels): " << sizes);
  // The two small regions of the golden (its others, over 1,000 pixels each, fail the pixel
  // count itself): both just over the structure's cluster limit of 40.
  for (const int64_t size : {103, 43}) {
    const image::Image lost = golden_with_region_lost(size);
    // Without the structure checks, the tier's pixel count alone lets it through.
    golden::GoldenTolerances plain = port_manifest().for_scene("table_knot");
    const diff::DiffResult counted = diff::diff_images(golden, lost, plain.image);
    CHECK(counted.verdict != diff::DiffResult::Verdict::kFail);
    const golden::SceneCheck c = judge("lost-" + std::to_string(size), "table_knot", lost);
    MESSAGE("lost " << size << " px: " << c.message);
    CHECK(c.status == golden::SceneCheck::Status::kFail);
    CHECK(c.clusters.largest.pixels > c.tolerances.structure.max_cluster);
  }
}

TEST_CASE("port tier: a half-pixel shift fails") {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  image::Image shifted = golden;  // sampled half a pixel to the right: the mean of x and x + 1
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x)
      for (size_t c = 0; c < golden.channels.size(); ++c)
        shifted.at(x, y, int(c)) = 0.5f * (golden.at(x, y, int(c)) +
                                           golden.at(std::min(x + 1, golden.width - 1), y, int(c)));
  const golden::SceneCheck c = judge("shift", "table_knot", shifted);
  MESSAGE("half-pixel shift: " << c.message);
  CHECK(c.status == golden::SceneCheck::Status::kFail);
}

TEST_CASE("port tier: one NaN fails") {
  // glint's EXR writer refuses a NaN (as it should), so this candidate is judged in memory,
  // on the same path check_candidate takes after reading the files.
  image::Image nan = image::read_image(kGolden / "table_knot" / "image.exr");
  nan.at(nan.width / 2, nan.height / 2, nan.channel_index("G")) =
      std::numeric_limits<float>::quiet_NaN();
  golden::SceneCheck c;
  c.name = "table_knot";
  c.tolerances = port_manifest().for_scene("table_knot");
  golden::CandidateOutputs candidate;
  candidate.image = &nan;
  golden::judge_outputs(c, kGolden, candidate, true);
  CHECK(c.status == golden::SceneCheck::Status::kFail);
  CHECK(c.message.find("non-finite") != std::string::npos);
}

TEST_CASE("port tier: 36 scattered silhouette pixels off by 0.3 pass") {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  const image::Image coverage = image::read_image(kGolden / "table_knot" / "highlight.exr");
  const int r = golden.channel_index("R");
  const int w = golden.width, h = golden.height;
  // The background is opaque, so an edge is where the colour jumps: a pixel whose R, G or B
  // differs from a 4-neighbour's by more than 0.1 (the silhouette), outside the highlights,
  // each more than 8 pixels (Chebyshev) from those taken before, in raster order, every 7th.
  auto jump = [&](int x, int y, int nx, int ny) {
    for (const char* ch : {"R", "G", "B"}) {
      const int c = golden.channel_index(ch);
      if (std::fabs(golden.at(x, y, c) - golden.at(nx, ny, c)) > 0.1f) return true;
    }
    return false;
  };
  std::vector<std::pair<int, int>> taken;
  int seen = 0;
  for (int y = 1; y + 1 < h && taken.size() < 36; ++y)
    for (int x = 1; x + 1 < w && taken.size() < 36; ++x) {
      if (coverage.at(x, y, 0) > 0) continue;
      const bool edge = jump(x, y, x - 1, y) || jump(x, y, x + 1, y) || jump(x, y, x, y - 1) ||
                        jump(x, y, x, y + 1);
      if (!edge || seen++ % 7 != 0) continue;
      bool far = true;
      for (const auto& [tx, ty] : taken)
        far = far && std::max(std::abs(tx - x), std::abs(ty - y)) > 8;
      if (far) taken.emplace_back(x, y);
    }
  REQUIRE(taken.size() == 36);
  image::Image edges = golden;
  for (const auto& [x, y] : taken) edges.at(x, y, r) += 0.3f;
  const golden::SceneCheck c = judge("edges", "table_knot", edges);
  MESSAGE("36 edge pixels: " << c.message);
  CHECK(c.status == golden::SceneCheck::Status::kPass);  // 0.055 %: not even a WARN
  CHECK(c.image.pixels_over_fail == 36);
  CHECK(c.clusters.largest.pixels == 1);
}

TEST_CASE("port tier: a 5e-4 bias on every value passes") {
  image::Image bias = image::read_image(kGolden / "table_knot" / "image.exr");
  for (float& v : bias.pixels) v += 5e-4f;
  const golden::SceneCheck c = judge("bias", "table_knot", bias);
  CHECK(c.status == golden::SceneCheck::Status::kPass);
  CHECK(c.image.pixels_over_fail == 0);
}

TEST_CASE("port tier: FLIP's figures are reported, and gate only where the manifest says") {
  // The shipped manifest computes FLIP for every image and gates nothing on it: a lost
  // highlight has a visible maximum, the golden itself none.
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  const golden::SceneCheck same = judge("flip-golden", "table_knot", golden);
  REQUIRE(same.flip_checked);
  REQUIRE(same.flip.computed);
  CHECK(same.flip.figures.max == 0);
  const golden::SceneCheck c = judge("flip-lost", "table_knot", golden_with_region_lost(103));
  REQUIRE(c.flip.computed);
  CHECK(c.flip.figures.max > 0.5);
  CHECK(c.message.find("FLIP") == std::string::npos);  // the tier fails it, FLIP does not gate
  // A 5e-4 bias: the tier passes it; with a manifest gate on FLIP's mean it fails, naming it.
  image::Image bias = golden;
  for (float& v : bias.pixels) v += 5e-4f;
  golden::SceneCheck gated;
  gated.name = "table_knot";
  gated.tolerances = port_manifest().for_scene("table_knot");
  gated.tolerances.flip.fail_mean = 3e-4;
  golden::CandidateOutputs candidate;
  candidate.image = &bias;
  ThreadPool pool(2);
  golden::judge_outputs(gated, kGolden, candidate, true, &pool);
  CHECK(gated.status == golden::SceneCheck::Status::kFail);
  CHECK(gated.message.find("image: FLIP mean ") == 0);
  CHECK(gated.message.find(" over 0.0003") != std::string::npos);
}

namespace {

// Up to `count` pixels where `want` holds, in raster order, none touching another (each more
// than 1 pixel, Chebyshev, from those taken before): scattered, so each is a cluster of one.
std::vector<std::pair<int, int>> scattered(int w, int h, size_t count,
                                           const std::function<bool(int, int)>& want) {
  std::vector<std::pair<int, int>> taken;
  std::vector<uint8_t> blocked(size_t(w) * size_t(h), 0);
  for (int y = 0; y < h && taken.size() < count; ++y)
    for (int x = 0; x < w && taken.size() < count; ++x) {
      if (blocked[size_t(y) * size_t(w) + size_t(x)] || !want(x, y)) continue;
      taken.emplace_back(x, y);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (x + dx >= 0 && x + dx < w && y + dy >= 0 && y + dy < h)
            blocked[size_t(y + dy) * size_t(w) + size_t(x + dx)] = 1;
    }
  return taken;
}

bool has_reason(const golden::SceneCheck& c, const std::string& reason) {
  return std::find(c.reasons.begin(), c.reasons.end(), reason) != c.reasons.end();
}

}  // namespace

// WARN levels (golden/port-manifest.json; docs/porting.md, "What WARN means"): each figure
// one step over its level WARNs (a pass, listed, with the figure's name as its reason), one
// step under it passes, and the fail threshold above it still fails.
TEST_CASE("port tier: WARN when a figure is over its warn level, PASS just under it") {
  const golden::GoldenTolerances t = port_manifest().for_scene("table_knot");
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  const image::Image coverage = image::read_image(kGolden / "table_knot" / "highlight.exr");
  const int w = golden.width, h = golden.height, r = golden.channel_index("R");
  const auto outside = [&](int x, int y) { return !(coverage.at(x, y, 0) > 0); };

  SUBCASE("the share of pixels over fail") {
    // Over warnpercent of the pixels, scattered; the level is below the fail threshold.
    REQUIRE(t.image.warn == t.image.fail);
    REQUIRE(t.image.warnpercent < t.image.failpercent);
    const int64_t level = int64_t(std::floor(t.image.warnpercent / 100 * double(w) * double(h)));
    for (const int64_t n : {level, level + 1}) {
      image::Image im = golden;
      for (const auto& [x, y] : scattered(w, h, size_t(n), outside)) im.at(x, y, r) += 0.3f;
      const golden::SceneCheck c = judge("warn-count-" + std::to_string(n), "table_knot", im);
      MESSAGE(n << " scattered pixels: " << std::string(golden::status_name(c.status)) << " "
                << c.message);
      CHECK(c.image.pixels_over_fail == n);
      CHECK(c.status ==
            (n > level ? golden::SceneCheck::Status::kWarn : golden::SceneCheck::Status::kPass));
      CHECK(has_reason(c, "count") == (n > level));
    }
  }
  SUBCASE("the largest cluster") {
    for (const int64_t n : {t.structure.warn_cluster, t.structure.warn_cluster + 1}) {
      image::Image im = golden;  // a line of n pixels in the background's second row
      for (int x = 2; x < 2 + n; ++x) im.at(x, 1, r) += 0.3f;
      const golden::SceneCheck c = judge("warn-cluster-" + std::to_string(n), "table_knot", im);
      MESSAGE(n << "-pixel line: " << std::string(golden::status_name(c.status)) << " "
                << c.message);
      CHECK(c.clusters.largest.pixels == n);
      CHECK(c.status == (n > t.structure.warn_cluster ? golden::SceneCheck::Status::kWarn
                                                      : golden::SceneCheck::Status::kPass));
      CHECK(has_reason(c, "cluster") == (n > t.structure.warn_cluster));
    }
    image::Image im = golden;  // and over max_cluster it fails
    for (int x = 2; x < 3 + t.structure.max_cluster; ++x) im.at(x, 1, r) += 0.3f;
    CHECK(judge("fail-cluster", "table_knot", im).status == golden::SceneCheck::Status::kFail);
  }
  SUBCASE("the highlight coverage") {
    // fig4_moved's highlights are small (808 covered pixels): the scattered pixels stay
    // under the count's warn level.
    const golden::GoldenTolerances ft = port_manifest().for_scene("fig4_moved");
    const image::Image g4 = image::read_image(kGolden / "fig4_moved" / "image.exr");
    const image::Image c4 = image::read_image(kGolden / "fig4_moved" / "highlight.exr");
    const auto inside = [&](int x, int y) { return c4.at(x, y, 0) > 0; };
    int64_t covered = 0;
    for (int y = 0; y < c4.height; ++y)
      for (int x = 0; x < c4.width; ++x) covered += inside(x, y);
    const int64_t level =
        int64_t(std::floor(ft.structure.highlight_warnpercent / 100 * double(covered)));
    for (const int64_t n : {level, level + 1}) {
      image::Image im = g4;
      const auto picked = scattered(g4.width, g4.height, size_t(n), inside);
      REQUIRE(int64_t(picked.size()) == n);
      // 0.3: over 1e-3 also after the position tolerance forgives delta times the step to
      // a neighbour (a highlight's border steps by up to about 1).
      for (const auto& [x, y] : picked) im.at(x, y, g4.channel_index("G")) += 0.3f;
      const golden::SceneCheck c = judge("warn-coverage-" + std::to_string(n), "fig4_moved", im);
      MESSAGE(n << " of " << covered << " covered pixels: "
                << std::string(golden::status_name(c.status)) << " " << c.message);
      CHECK(c.highlight_over == n);
      CHECK(c.status ==
            (n > level ? golden::SceneCheck::Status::kWarn : golden::SceneCheck::Status::kPass));
      CHECK(has_reason(c, "coverage") == (n > level));
    }
  }
  SUBCASE("a float's share of its tolerance") {
    REQUIRE(t.json.warn > 0);
    for (const double share : {t.json.warn - 0.02, t.json.warn + 0.02}) {
      json projectors = read_json(kGolden / "table_knot" / "projectors.json");
      json& v = projectors["projectors"][0]["normal"][0];
      REQUIRE(std::abs(v.get<double>()) < 1);  // |v| < 1: the absolute tolerance is the looser
      v = v.get<double>() + share * t.json.number.abs;
      const golden::SceneCheck c =
          judge("warn-json", "table_knot", golden, {{"projectors.json", projectors}});
      MESSAGE("normal off by " << share << " of its tolerance: "
                               << std::string(golden::status_name(c.status)) << " " << c.message);
      CHECK(c.status == (share > t.json.warn ? golden::SceneCheck::Status::kWarn
                                             : golden::SceneCheck::Status::kPass));
      CHECK(has_reason(c, "projectors.json /projectors/0/normal/0") == (share > t.json.warn));
    }
  }
}

TEST_CASE("port tier: position_tolerated forgives delta times the golden's steepest step") {
  // One row: a step of 0.5 between pixels 0 and 1, flat after it, so G = 0.5, 0.5, 0.
  image::Image golden(3, 1, {"R"});
  golden.pixels = {0.0f, 0.5f, 0.5f};
  image::Image near(3, 1, {"R"});
  near.pixels = {0.05f, 0.55f, 0.5001f};  // within 1/8 of the step; the flat pixel is not
  const image::Image a = golden::position_tolerated(golden, near, {}, 0.125);
  CHECK(a.pixels == std::vector<float>{0.0f, 0.5f, 0.5001f});
  image::Image far(3, 1, {"R"});
  far.pixels = {0.1f, 0.4f, std::numeric_limits<float>::quiet_NaN()};
  const image::Image b = golden::position_tolerated(golden, far, {}, 0.125);
  CHECK(b.pixels[0] == doctest::Approx(0.0375).epsilon(1e-6));  // 0.1 less 0.0625
  CHECK(b.pixels[1] == doctest::Approx(0.4625).epsilon(1e-6));
  CHECK(std::isnan(b.pixels[2]));  // left for the comparison to fail
  CHECK(golden::position_tolerated(golden, far, {}, 0).pixels[0] == 0.1f);
  image::Image other(2, 1, {"R"});  // another size: unchanged, the comparison says why
  other.pixels = {1.0f, 2.0f};
  CHECK(golden::position_tolerated(golden, other, {}, 0.125).pixels == other.pixels);
}

namespace {
// `scene`'s candidate judged in memory under `t` (the path check_candidate takes after
// reading the files).
golden::SceneCheck judge_in_memory(const std::string& scene, const image::Image& image,
                                   const golden::GoldenTolerances& t,
                                   const std::map<std::string, json>& documents = {}) {
  golden::SceneCheck c;
  c.name = scene;
  c.tolerances = t;
  golden::CandidateOutputs candidate;
  candidate.image = &image;
  candidate.documents = documents;
  golden::judge_outputs(c, kGolden, candidate, true);
  return c;
}
}  // namespace

TEST_CASE("port tier: the golden seen half its position tolerance off passes, without it fails") {
  // What a GPU's sampler and rasterizer do within their specs (8-bit filter weights, 8
  // sub-pixel bits): the picture a small fraction of a pixel off. Sampled delta / 2 of a
  // pixel to the right (linear between x and x + 1), table_knot's every edge and texture
  // ramp moves; the raw per-pixel check fails it, the shipped one forgives it.
  const golden::GoldenTolerances t = port_manifest().for_scene("table_knot");
  const double delta = t.structure.position;
  REQUIRE(delta > 0);
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  image::Image moved = golden;
  const float f = float(delta / 2);
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x)
      for (size_t c = 0; c < golden.channels.size(); ++c) {
        const float g = golden.at(x, y, int(c));
        moved.at(x, y, int(c)) =
            g + f * (golden.at(std::min(x + 1, golden.width - 1), y, int(c)) - g);
      }
  const golden::SceneCheck shipped = judge_in_memory("table_knot", moved, t);
  MESSAGE("moved by delta/2 = " << delta / 2
                                << " px: " << std::string(golden::status_name(shipped.status))
                                << " " << shipped.message);
  CHECK(shipped.status == golden::SceneCheck::Status::kPass);
  CHECK(shipped.image.pixels_over_fail == 0);
  golden::GoldenTolerances raw = t;
  raw.structure.position = 0;
  const golden::SceneCheck unforgiven = judge_in_memory("table_knot", moved, raw);
  MESSAGE("without the position tolerance: " << unforgiven.message);
  CHECK(unforgiven.status == golden::SceneCheck::Status::kFail);
  // Moved by 3 delta, the forgiven share is a third: it still fails.
  image::Image far = golden;
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x)
      for (size_t c = 0; c < golden.channels.size(); ++c) {
        const float g = golden.at(x, y, int(c));
        far.at(x, y, int(c)) =
            g + float(3 * delta) * (golden.at(std::min(x + 1, golden.width - 1), y, int(c)) - g);
      }
  CHECK(judge_in_memory("table_knot", far, t).status == golden::SceneCheck::Status::kFail);
}

TEST_CASE("port tier: a half-float target's rounding above 1 passes, a larger error fails") {
  // An RGBA16F target rounds to 2^-11 relative; blended twice (base pass, additive highlight
  // pass) that is up to 2^-10, which at hl_intensity_add's 2.37 is 2.3e-3, over the 1e-3.
  const golden::GoldenTolerances t = port_manifest().for_scene("hl_intensity_add");
  REQUIRE(t.image.failrel == doctest::Approx(std::ldexp(1.0, -10)));
  REQUIRE(t.image.warnrel == t.image.failrel);
  const image::Image golden = image::read_image(kGolden / "hl_intensity_add" / "image.exr");
  auto scaled_above_1 = [&](double relative) {
    image::Image im = golden;
    int64_t n = 0;
    for (float& v : im.pixels)
      if (v > 1) v = float(double(v) * (1 + relative)), ++n;
    REQUIRE(n > 0);
    return im;
  };
  const golden::SceneCheck half =
      judge_in_memory("hl_intensity_add", scaled_above_1(0.9 * t.image.failrel), t);
  MESSAGE("values above 1 off by 0.9 of 2^-10: " << std::string(golden::status_name(half.status))
                                                 << " " << half.message);
  CHECK(half.status == golden::SceneCheck::Status::kPass);
  golden::GoldenTolerances absolute = t;
  absolute.image.failrel = absolute.image.warnrel = 0;
  CHECK(
      judge_in_memory("hl_intensity_add", scaled_above_1(0.9 * t.image.failrel), absolute).status ==
      golden::SceneCheck::Status::kFail);
  const golden::SceneCheck worse =
      judge_in_memory("hl_intensity_add", scaled_above_1(3 * t.image.failrel), t);
  MESSAGE("off by 3 times 2^-10: " << worse.message);
  CHECK(worse.status == golden::SceneCheck::Status::kFail);
}

TEST_CASE("port tier: a float point search's barycentrics are judged at sqrt(float eps)") {
  // The point of maximal N.H is where the objective is flat: float32 finds it only to about
  // sqrt(2^-24) = 2.4e-4 of the triangle, while N.H there is second order (kept at 1e-4).
  const golden::GoldenTolerances t = port_manifest().for_scene("table_knot");
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  for (const double off : {3e-4, 3e-3}) {
    json projectors = read_json(kGolden / "table_knot" / "projectors.json");
    json& b = projectors["projectors"][0]["barycentric"];
    b[0] = b[0].get<double>() + off;
    b[1] = b[1].get<double>() - off;
    const golden::SceneCheck c =
        judge_in_memory("table_knot", golden, t, {{"projectors.json", projectors}});
    MESSAGE("barycentric off by " << off << ": " << std::string(golden::status_name(c.status))
                                  << " " << c.message);
    CHECK(c.status ==
          (off < 1e-3 ? golden::SceneCheck::Status::kPass : golden::SceneCheck::Status::kFail));
  }
  json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  json& v = projectors["projectors"][0]["n_dot_h"];
  v = v.get<double>() - 5e-4;
  CHECK(judge_in_memory("table_knot", golden, t, {{"projectors.json", projectors}}).status ==
        golden::SceneCheck::Status::kFail);
}

TEST_CASE("port tier: a lost projector fails, naming the light and the seed triangle") {
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  REQUIRE(projectors["projectors"].size() > 1);
  const int64_t seed = projectors["projectors"][0]["triangle"].get<int64_t>();
  projectors["projectors"].erase(0);
  const golden::SceneCheck c =
      judge("lost-projector", "table_knot", golden, {{"projectors.json", projectors}});
  CHECK(c.status == golden::SceneCheck::Status::kFail);
  CHECK(c.message.find("light 0:") != std::string::npos);
  CHECK(c.message.find("seed triangles missing [" + std::to_string(seed) + "]") !=
        std::string::npos);
  CHECK(c.not_provided == std::vector<std::string>{"curvature.json"});
}

TEST_CASE("port tier: a principal frame turned by pi passes, a reflected one fails") {
  // The sign of e_max is the line field's arbitrary choice (golden_check.cpp,
  // frames_turned_to_golden): a port whose frame is the golden's turned by pi about the
  // normal computed the same frame; one with e_max alone negated has the wrong handedness.
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  const json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  auto negated = [](json doc, std::initializer_list<const char*> keys) {
    for (const char* key : keys)
      for (auto& x : doc["projectors"][0][key]) x = -x.get<double>();
    return doc;
  };
  const golden::SceneCheck turned =
      judge("frame-turned", "table_knot", golden,
            {{"projectors.json", negated(projectors, {"e_max", "e_min", "right", "up"})}});
  CHECK(turned.status == golden::SceneCheck::Status::kPass);
  const golden::SceneCheck reflected = judge("frame-reflected", "table_knot", golden,
                                             {{"projectors.json", negated(projectors, {"e_max"})}});
  CHECK(reflected.status == golden::SceneCheck::Status::kFail);
  CHECK(reflected.message.find("/projectors/0/e_max/") != std::string::npos);
  // A traced footprint's rays are numbered from e_max: turned by pi, its ray k is the
  // golden's ray k + rays/2 (footprint_knot: 32 rays); unrenumbered, they fail.
  const image::Image knot = image::read_image(kGolden / "footprint_knot" / "image.exr");
  json traced = negated(read_json(kGolden / "footprint_knot" / "projectors.json"),
                        {"e_max", "e_min", "right", "up"});
  json& t = traced["projectors"][0]["traced"];
  const size_t n = t["rays"].get<size_t>();
  REQUIRE(t["extents"].size() == n);
  const json unrenumbered = traced;
  for (const char* key : {"extents", "ends"}) {
    json renumbered = json::array();
    for (size_t k = 0; k < n; ++k) renumbered.push_back(t[key][(k + n / 2) % n]);
    t[key] = renumbered;
  }
  CHECK(
      judge("frame-turned-traced", "footprint_knot", knot, {{"projectors.json", traced}}).status ==
      golden::SceneCheck::Status::kPass);
  CHECK(
      judge("frame-turned-traced-rays", "footprint_knot", knot, {{"projectors.json", unrenumbered}})
          .status == golden::SceneCheck::Status::kFail);
}

TEST_CASE("port tier: a scene the candidate lacks is MISSING, not skipped") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-cases" / "empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const golden::SceneCheck c = golden::check_candidate("table_knot", dir, kGolden, port_manifest());
  CHECK(c.status == golden::SceneCheck::Status::kMissing);
}

TEST_CASE("port tier: the documents without the image are MISSING, naming what was given") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-cases" / "no-image";
  fs::remove_all(dir);
  fs::create_directories(dir / "table_knot");
  fs::copy_file(kGolden / "table_knot" / "projectors.json", dir / "table_knot" / "projectors.json");
  const golden::SceneCheck c = golden::check_candidate("table_knot", dir, kGolden, port_manifest());
  CHECK(c.status == golden::SceneCheck::Status::kMissing);
  CHECK(c.message.find("image.exr not provided (the image is the main output; given: "
                       "projectors.json)") != std::string::npos);
  // A projectors.json that fails is said too, after the missing image.
  json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  projectors["projectors"].erase(0);
  std::ofstream(dir / "table_knot" / "projectors.json") << projectors.dump(2);
  const golden::SceneCheck f = golden::check_candidate("table_knot", dir, kGolden, port_manifest());
  CHECK(f.status == golden::SceneCheck::Status::kMissing);
  CHECK(f.message.find("given: projectors.json); projectors.json: light 0:") != std::string::npos);
}

// The candidate folder of the CLI tests (tests/cli/golden.cmake, a CTest fixture): every
// golden scene's image.exr and documents, except table_knot, whose 103-pixel highlight region
// is replaced by the base shading; and for glint diff, a projectors document that lost its
// first projector's kept triangle, and an sRGB PNG of a golden.
TEST_CASE("write the port check CLI fixture") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-cli";
  fs::remove_all(dir);
  for (const auto& scene : golden::list_golden_scenes(kGolden)) {
    fs::create_directories(dir / "candidate" / scene.name);
    for (const char* f : {"image.exr", "projectors.json", "curvature.json"})
      if (fs::exists(kGolden / scene.name / f))
        fs::copy_file(kGolden / scene.name / f, dir / "candidate" / scene.name / f);
  }
  const image::Image golden = image::read_image(kGolden / "table_knot" / "image.exr");
  image::write_exr(dir / "candidate" / "table_knot" / "image.exr", golden_with_region_lost(103));

  json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  auto& kept = projectors["projectors"][0]["triangles"];
  REQUIRE(kept.size() > 2);
  kept.erase(1);
  std::ofstream(dir / "projectors-lost-triangle.json") << projectors.dump(2);
  image::write_png(dir / "table_knot.png", golden);
  CHECK(fs::exists(dir / "candidate" / "table_knot" / "image.exr"));
}
