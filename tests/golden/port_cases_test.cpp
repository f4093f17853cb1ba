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

#include <cmath>
#include <fstream>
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
  const image::Image base = base_shading("table_knot");
  std::vector<int32_t> labels;
  const std::vector<diff::PixelCluster> regions = highlight_regions("table_knot", &labels);
  std::string sizes;
  for (const auto& r : regions) sizes += std::to_string(r.pixels) + " ";
  MESSAGE("table_knot highlight regions (pixels): " << sizes);
  // The two small regions of the golden (its others, over 1,000 pixels each, fail the pixel
  // count itself): both just over the structure's cluster limit of 40.
  for (const int64_t size : {103, 43}) {
    int id = -1;
    for (size_t i = 0; i < regions.size(); ++i)
      if (regions[i].pixels == size) id = int(i);
    REQUIRE_MESSAGE(id >= 0, "no highlight region of " << size << " pixels in table_knot");
    image::Image lost = golden;
    replace_region(lost, base, labels, id);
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
  CHECK(c.status != golden::SceneCheck::Status::kFail);
  CHECK(c.image.pixels_over_fail == 36);
  CHECK(c.clusters.largest.pixels == 1);
}

TEST_CASE("port tier: a 5e-4 bias on every value passes") {
  image::Image bias = image::read_image(kGolden / "table_knot" / "image.exr");
  for (float& v : bias.pixels) v += 5e-4f;
  const golden::SceneCheck c = judge("bias", "table_knot", bias);
  CHECK(c.status != golden::SceneCheck::Status::kFail);
  CHECK(c.image.pixels_over_fail == 0);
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

TEST_CASE("port tier: a scene the candidate lacks is MISSING, not skipped") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-cases" / "empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const golden::SceneCheck c = golden::check_candidate("table_knot", dir, kGolden, port_manifest());
  CHECK(c.status == golden::SceneCheck::Status::kMissing);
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
  std::vector<int32_t> labels;
  const auto regions = highlight_regions("table_knot", &labels);
  int id = -1;
  for (size_t i = 0; i < regions.size(); ++i)
    if (regions[i].pixels == 103) id = int(i);
  REQUIRE(id >= 0);
  image::Image lost = golden;
  replace_region(lost, base_shading("table_knot"), labels, id);
  image::write_exr(dir / "candidate" / "table_knot" / "image.exr", lost);

  json projectors = read_json(kGolden / "table_knot" / "projectors.json");
  auto& kept = projectors["projectors"][0]["triangles"];
  REQUIRE(kept.size() > 2);
  kept.erase(1);
  std::ofstream(dir / "projectors-lost-triangle.json") << projectors.dump(2);
  image::write_png(dir / "table_knot.png", golden);
  CHECK(fs::exists(dir / "candidate" / "table_knot" / "image.exr"));
}
