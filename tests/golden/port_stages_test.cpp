// `glint port check` says per stage where a candidate's numbers come from (port_check.h):
// computed by the port, taken from the reference (by its port.json, port/dump.h), or not
// provided; a port.json that cannot be read fails the scene, named.
#include <doctest/doctest.h>

#include <fstream>

#include "glint/golden/junit.h"
#include "glint/golden/port_check.h"

namespace fs = std::filesystem;
using namespace glint;

namespace {

const fs::path kGolden = fs::path(GLINT_SOURCE_DIR) / "golden";

golden::SceneCheck judge(const std::string& case_name, const char* port_json,
                         bool with_curvature = true) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-stages" / case_name;
  fs::remove_all(dir);
  fs::create_directories(dir / "table_knot");
  for (const char* f : {"image.exr", "projectors.json", "curvature.json"})
    if (with_curvature || std::string(f) != "curvature.json")
      fs::copy_file(kGolden / "table_knot" / f, dir / "table_knot" / f);
  if (port_json) std::ofstream(dir / "table_knot" / "port.json") << port_json;
  return golden::check_candidate("table_knot", dir, kGolden,
                                 golden::load_manifest(kGolden / "port-manifest.json"));
}

using Stages = std::vector<std::pair<std::string, std::string>>;

}  // namespace

TEST_CASE("port check: each stage computed by the port, taken from the reference, or absent") {
  const golden::SceneCheck declared = judge("declared", R"({"version": 1, "stages": {
      "image.exr": "port", "projectors.json": "port", "curvature.json": "reference"}})");
  CHECK(declared.status == golden::SceneCheck::Status::kPass);
  CHECK(declared.stages == Stages{{"image.exr", "computed by the port"},
                                  {"projectors.json", "computed by the port"},
                                  {"curvature.json", "taken from the reference"}});
  CHECK(golden::scene_figures(declared).find("curvature.json taken from the reference") !=
        std::string::npos);

  // Without port.json every file given is the port's own; a missing one is not provided.
  const golden::SceneCheck plain = judge("plain", nullptr, false);
  CHECK(plain.stages == Stages{{"image.exr", "computed by the port"},
                               {"projectors.json", "computed by the port"},
                               {"curvature.json", "not provided"}});
}

TEST_CASE("port check: a port.json that cannot be read fails the scene, named") {
  const golden::SceneCheck junk = judge("junk", "{not json");
  CHECK(junk.status == golden::SceneCheck::Status::kFail);
  CHECK(junk.message.find("port.json: line 1: invalid JSON") != std::string::npos);  // json_file.h
  const golden::SceneCheck odd = judge("odd", R"({"stages": {"image.exr": "borrowed"}})");
  CHECK(odd.status == golden::SceneCheck::Status::kFail);
  CHECK(odd.message.find("/stages/image.exr") != std::string::npos);
}
