// Golden checks end to end on tiny scenes in a scratch folder: discovery, shards, the
// manifest, missing goldens, update (only what changed), check (pass, one-pixel fault),
// documents, and the report.
#include <doctest/doctest.h>

#include <fstream>

#include "glint/core/error.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/golden_report.h"
#include "glint/image/read_image.h"
#include "glint/image/write_image.h"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

namespace {

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string sphere_scene(int size, const char* albedo) {
  return std::string(R"({"image": {"width": )") + std::to_string(size) + R"(, "height": )" +
         std::to_string(size) +
         R"(}, "lights": [{"type": "directional", "direction": [1, 1, 1]}],
  "material": {"shading": "phong", "albedo": )" +
         albedo + R"(, "ks": 0.5, "shininess": 40},
  "mesh": {"procedural": "sphere", "radius": 1, "resolution_u": 16, "resolution_v": 8}})";
}

// A fresh scratch folder with scenes/{alpha,beta}.json and an empty golden/.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "golden" / name;
  fs::remove_all(dir);
  write_file(dir / "scenes" / "alpha.json", sphere_scene(24, "[0.8, 0.3, 0.2]"));
  write_file(dir / "scenes" / "beta.json", sphere_scene(20, "[0.2, 0.3, 0.8]"));
  write_file(dir / "scenes" / "notes.txt", "not a scene");
  fs::create_directories(dir / "golden");
  return dir;
}

}  // namespace

TEST_CASE("list_scenes takes every *.json in name order, shards split them exactly once") {
  const fs::path dir = scratch("list");
  write_file(dir / "scenes" / "0_first.json", sphere_scene(8, "[1, 1, 1]"));
  const auto scenes = golden::list_scenes(dir / "scenes");
  REQUIRE(scenes.size() == 3);
  CHECK(scenes[0].name == "0_first");
  CHECK(scenes[1].name == "alpha");
  CHECK(scenes[2].name == "beta");

  CHECK(golden::select_shard(scenes, golden::parse_shard("1/2")).size() == 2);
  CHECK(golden::select_shard(scenes, golden::parse_shard("2/2")).size() == 1);
  CHECK(golden::select_shard(scenes, golden::parse_shard("2/2"))[0].name == "alpha");
  for (int n = 1; n <= 5; ++n) {
    std::vector<std::string> seen;
    for (int k = 1; k <= n; ++k)
      for (const auto& s : golden::select_shard(scenes, {k, n})) seen.push_back(s.name);
    std::sort(seen.begin(), seen.end());
    CHECK(seen == std::vector<std::string>{"0_first", "alpha", "beta"});
  }
  for (const char* bad : {"0/2", "3/2", "1/0", "2", "a/b", "1/2/3", "-1/2", ""})
    CHECK_THROWS_AS(golden::parse_shard(bad), std::invalid_argument);
  CHECK_THROWS_AS(golden::list_scenes(dir / "nowhere"), InputError);
  CHECK_THROWS_AS(golden::list_scenes(dir / "golden"), InputError);  // holds no scene
}

TEST_CASE("a missing golden is not a pass: it says how to create it") {
  const fs::path dir = scratch("missing");
  ThreadPool pool(2);
  const auto scenes = golden::list_scenes(dir / "scenes");
  const golden::SceneCheck c =
      golden::check_scene(scenes[0], dir / "golden", golden::GoldenManifest{}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kMissing);
  CHECK(c.message.find("glint golden update --only alpha") != std::string::npos);
  CHECK(c.rendered.width == 24);
}

TEST_CASE("update creates, then rewrites nothing, check passes, a one-pixel change fails") {
  const fs::path dir = scratch("update");
  ThreadPool pool(2);
  const auto scenes = golden::list_scenes(dir / "scenes");
  const fs::path golden = dir / "golden";

  golden::SceneUpdate u = golden::update_scene(scenes[0], golden, pool);
  REQUIRE(u.files.size() == 1);
  CHECK(u.files[0].file == "alpha/image.exr");
  CHECK(u.files[0].kind == golden::FileChange::Kind::kCreated);
  const fs::path exr = golden / "alpha" / "image.exr";
  REQUIRE(fs::exists(exr));
  const auto written = fs::last_write_time(exr);

  u = golden::update_scene(scenes[0], golden, pool);  // same output: nothing rewritten
  CHECK(u.files[0].kind == golden::FileChange::Kind::kUnchanged);
  CHECK(fs::last_write_time(exr) == written);

  golden::SceneCheck c = golden::check_scene(scenes[0], golden, golden::GoldenManifest{}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kPass);
  CHECK(c.image.max_error == 0);
  CHECK(c.frame_ms > 0);

  // One value of one pixel off by 2e-6 (twice the default fail threshold): a fail.
  image::Image g = image::read_image(exr);
  g.at(12, 12, g.channel_index("G")) += 2e-6f;
  image::write_exr(exr, g);
  c = golden::check_scene(scenes[0], golden, golden::GoldenManifest{}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kFail);
  CHECK(c.image.pixels_over_fail == 1);
  CHECK(c.image.max_x == 12);
  CHECK(c.message.rfind("image: ", 0) == 0);

  // Half a threshold off: passes the fail test, but the default warn = 0 notices it.
  g.at(12, 12, g.channel_index("G")) -= 1.5e-6f;
  image::write_exr(exr, g);
  c = golden::check_scene(scenes[0], golden, golden::GoldenManifest{}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kWarn);

  // update says what changed and by how much, and restores the golden.
  u = golden::update_scene(scenes[0], golden, pool);
  CHECK(u.files[0].kind == golden::FileChange::Kind::kChanged);
  CHECK(u.files[0].how_much.find("at (12, 12) G") != std::string::npos);
  CHECK(u.files[0].how_much.find("1 of 576 pixels differ") != std::string::npos);
  CHECK(golden::check_scene(scenes[0], golden, golden::GoldenManifest{}, pool).status ==
        golden::SceneCheck::Status::kPass);
}

TEST_CASE("the manifest's per-scene tolerance decides, a changed scene fails") {
  const fs::path dir = scratch("manifest");
  ThreadPool pool(1);
  const auto scenes = golden::list_scenes(dir / "scenes");
  golden::update_scene(scenes[1], dir / "golden", pool);
  // Change the scene's colour: far over the default threshold.
  write_file(dir / "scenes" / "beta.json", sphere_scene(20, "[0.2, 0.3, 0.9]"));
  CHECK(golden::check_scene(scenes[1], dir / "golden", golden::GoldenManifest{}, pool).status ==
        golden::SceneCheck::Status::kFail);
  const golden::GoldenManifest loose = golden::parse_manifest(
      json::parse(R"({"scenes": {"beta": {"image": {"fail": 0.5, "warn": 0.5}}}})"), "m");
  CHECK(golden::check_scene(scenes[1], dir / "golden", loose, pool).status ==
        golden::SceneCheck::Status::kPass);
  // A different size is a mismatch whatever the tolerance.
  write_file(dir / "scenes" / "beta.json", sphere_scene(21, "[0.2, 0.3, 0.8]"));
  const golden::SceneCheck c = golden::check_scene(scenes[1], dir / "golden", loose, pool);
  CHECK(c.status == golden::SceneCheck::Status::kFail);
  CHECK(c.message.find("size differs") != std::string::npos);
}

TEST_CASE("a golden document the renderer does not provide fails, update removes it") {
  const fs::path dir = scratch("documents");
  ThreadPool pool(1);
  const auto scenes = golden::list_scenes(dir / "scenes");
  golden::update_scene(scenes[0], dir / "golden", pool);
  write_file(dir / "golden" / "alpha" / "projectors.json", "[]");
  golden::SceneCheck c =
      golden::check_scene(scenes[0], dir / "golden", golden::GoldenManifest{}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kFail);
  REQUIRE(c.documents.size() == 1);
  CHECK(c.documents[0].status == golden::DocumentCheck::Status::kMissingNew);
  const golden::SceneUpdate u = golden::update_scene(scenes[0], dir / "golden", pool);
  REQUIRE(u.files.size() == 2);
  CHECK(u.files[1].kind == golden::FileChange::Kind::kRemoved);
  CHECK_FALSE(fs::exists(dir / "golden" / "alpha" / "projectors.json"));
}

TEST_CASE("a scene that cannot be loaded is an error, not a pass") {
  const fs::path dir = scratch("error");
  write_file(dir / "scenes" / "broken.json", R"({"image": {"width": -3}})");
  ThreadPool pool(1);
  const golden::SceneCheck c =
      golden::check_scene({"broken", dir / "scenes" / "broken.json"}, dir / "golden", {}, pool);
  CHECK(c.status == golden::SceneCheck::Status::kError);
  CHECK_FALSE(c.message.empty());
}

TEST_CASE("the report: failures first, pictures beside it, the same figures as JSON") {
  const fs::path dir = scratch("report");
  ThreadPool pool(2);
  const auto scenes = golden::list_scenes(dir / "scenes");
  golden::update_scene(scenes[0], dir / "golden", pool);
  golden::update_scene(scenes[1], dir / "golden", pool);
  image::Image g = image::read_image(dir / "golden" / "beta" / "image.exr");
  g.at(3, 4, 0) = 0.5f;
  image::write_exr(dir / "golden" / "beta" / "image.exr", g);
  std::vector<golden::SceneCheck> checks;
  for (const auto& s : scenes) checks.push_back(golden::check_scene(s, dir / "golden", {}, pool));
  golden::write_golden_report(dir / "report", checks, golden::ReportContext{});

  std::ifstream in(dir / "report" / "report.json");
  const json r = json::parse(in);
  CHECK(r["summary"]["scenes"] == 2);
  CHECK(r["summary"]["failed"] == 1);
  REQUIRE(r["scenes"].size() == 2);
  CHECK(r["scenes"][0]["name"] == "beta");  // the failure comes first
  CHECK(r["scenes"][0]["status"] == "FAIL");
  CHECK(r["scenes"][0]["image"]["max"]["x"] == 3);
  CHECK(r["scenes"][1]["status"] == "PASS");
  CHECK(r["scenes"][1]["frame_ms"].get<double>() > 0);
  for (const char* f : {"new.png", "golden.png", "heat.png"}) {
    CHECK(fs::exists(dir / "report" / "beta" / f));
    CHECK(fs::exists(dir / "report" / "alpha" / f));
  }
  std::ifstream html_in(dir / "report" / "index.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), {});
  CHECK(html.find("1 of 2 scenes failed") != std::string::npos);
  CHECK(html.find("beta/heat.png") < html.find("alpha/heat.png"));
}
