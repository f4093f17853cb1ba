// golden/manifest.json: layering default <- scene, validation, and the committed manifest.
#include <doctest/doctest.h>

#include "glint/core/error.h"
#include "glint/golden/manifest.h"

using namespace glint;
using json = nlohmann::json;

namespace {

// The one-line error a manifest text gives ("no error" when it parses).
std::string manifest_error(const char* text) {
  try {
    golden::parse_manifest(json::parse(text), "m.json");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

}  // namespace

TEST_CASE("built-in defaults: 1e-6 absolute, no pixel over, any difference warns") {
  const golden::GoldenTolerances t = golden::GoldenManifest{}.for_scene("anything");
  CHECK(t.image.fail == 1e-6);
  CHECK(t.image.failpercent == 0);
  CHECK(t.image.warn == 0);
  CHECK(t.json.number.abs == 1e-9);
}

TEST_CASE("a scene entry overrides the default field by field") {
  const auto m = golden::parse_manifest(json::parse(R"({
    "comment": "x",
    "scenes": {"knot": {"image": {"failpercent": 0.5, "hardfail": "inf"},
                        "json": {"fields": {"relative_residual": {"abs": 1e-6}}}}},
    "default": {"image": {"fail": 1e-5}, "json": {"abs": 1e-7, "rel": 1e-8}}
  })"),
                                        "m.json");
  const golden::GoldenTolerances knot = m.for_scene("knot"), other = m.for_scene("other");
  CHECK(knot.image.fail == 1e-5);  // from the default
  CHECK(knot.image.failpercent == 0.5);
  CHECK(std::isinf(knot.image.hardfail));
  CHECK(knot.json.fields.at("relative_residual").abs == 1e-6);
  CHECK(knot.json.fields.at("relative_residual").rel == 1e-8);  // inherits the default's
  CHECK(other.image.failpercent == 0);
  CHECK(other.json.number.abs == 1e-7);
  CHECK(other.json.fields.empty());
  CHECK(golden::to_json(knot)["image"]["hardfail"] == "inf");
  // A field beside the section's own abs and rel inherits the section's, not the built-in.
  const golden::GoldenTolerances same = golden::parse_manifest(json::parse(R"({"default":
      {"json": {"abs": 1e-4, "rel": 1e-4, "fields": {"barycentric": {"abs": 1e-3}}}}})"),
                                                               "m.json")
                                            .for_scene("x");
  CHECK(same.json.fields.at("barycentric").abs == 1e-3);
  CHECK(same.json.fields.at("barycentric").rel == 1e-4);
}

TEST_CASE("bad manifests name the place") {
  const auto message = manifest_error;
  CHECK(message(R"({"default": {"image": {"fial": 1}}})").find("m.json: /default/image/fial") == 0);
  CHECK(message(R"({"default": {"image": {"fail": -1}}})").find("/default/image/fail") !=
        std::string::npos);
  CHECK(message(R"({"scenes": {"a": {"image": {"failpercent": 200}}}})").find("/scenes/a/image") !=
        std::string::npos);
  CHECK(message(R"({"scenes": {"a": {"json": {"abss": 1}}}})").find("/scenes/a/json/abss") !=
        std::string::npos);
  CHECK(message(R"({"defaults": {}})").find("/defaults: unknown key") != std::string::npos);
  CHECK(message(R"({"default": {"json": {"warn": 0}}})")
            .find("/default/json/warn: expected a "
                  "fraction") != std::string::npos);
  CHECK(message(R"({"default": {"structure": {"warn_cluster": 1.5}}})")
            .find("/default/structure/warn_cluster: expected an integer") != std::string::npos);
  CHECK(message(R"({"default": {"structure": {"highlight_warnpercent": 101}}})")
            .find("/default/structure/highlight_warnpercent") != std::string::npos);
  CHECK(message(R"([1])").find("expected an object") != std::string::npos);
}

TEST_CASE("the committed golden/manifest.json is valid") {
  const golden::GoldenManifest m =
      golden::load_manifest(std::filesystem::path(GLINT_SOURCE_DIR) / "golden" / "manifest.json");
  CHECK(m.document.contains("default"));
  CHECK(m.for_scene("sphere_phong").image.fail > 0);
}

TEST_CASE("a manifest's flip entry turns FLIP on, with its gates, bad values name the place") {
  const auto m = golden::parse_manifest(json::parse(R"({
    "default": {"flip": {"ppd": 40}},
    "scenes": {"knot": {"flip": {"exposure": [-1, 3, 5], "fail_mean": 0.01, "fail_p95": 0.1}}}
  })"),
                                        "m.json");
  const golden::GoldenTolerances knot = m.for_scene("knot"), other = m.for_scene("other");
  CHECK(other.flip.enabled);
  CHECK(other.flip.ppd == 40);
  CHECK_FALSE(other.flip.exposure);
  CHECK_FALSE(other.flip.fail_mean);
  CHECK(knot.flip.ppd == 40);  // from the default
  REQUIRE(knot.flip.exposure);
  CHECK(knot.flip.exposure->count == 5);
  CHECK(*knot.flip.fail_mean == 0.01);
  CHECK(*knot.flip.fail_p95 == 0.1);
  CHECK(golden::to_json(knot)["flip"]["exposure"] == json::array({-1.0, 3.0, 5}));
  CHECK(golden::to_json(other)["flip"]["exposure"] == "automatic");
  CHECK_FALSE(golden::GoldenManifest{}.for_scene("x").flip.enabled);
  CHECK_FALSE(golden::to_json(golden::GoldenManifest{}.for_scene("x")).contains("flip"));
  const auto message = manifest_error;
  CHECK(message(R"({"default": {"flip": {"ppd": 0}}})").find("m.json: /default/flip/ppd") == 0);
  CHECK(message(R"({"default": {"flip": {"fail_mean": 2}}})")
            .find("/default/flip/fail_mean: "
                  "expected a FLIP error") != std::string::npos);
  CHECK(
      message(R"({"default": {"flip": {"exposure": [3, 1, 2]}}})").find("start must not exceed") !=
      std::string::npos);
  CHECK(message(R"({"default": {"flip": {"exposure": [0, 1]}}})").find("[START, STOP, COUNT]") !=
        std::string::npos);
  CHECK(message(R"({"default": {"flip": {"mean": 1}}})").find("unknown FLIP tolerance") !=
        std::string::npos);
}

TEST_CASE("the committed golden/port-manifest.json reports FLIP and gates nothing on it") {
  const golden::GoldenManifest m = golden::load_manifest(std::filesystem::path(GLINT_SOURCE_DIR) /
                                                         "golden" / "port-manifest.json");
  const golden::GoldenTolerances t = m.for_scene("table_knot");
  CHECK(t.flip.enabled);
  CHECK(t.flip.ppd == 67);
  CHECK_FALSE(t.flip.fail_mean);
  CHECK_FALSE(t.flip.fail_p95);
}

TEST_CASE("WARN levels: read, layered per scene, and reported as written") {
  const golden::GoldenManifest m =
      golden::parse_manifest(json::parse(R"({"default": {"json": {"abs": 1e-4, "warn": 0.5},
                                  "structure": {"max_cluster": 40, "warn_cluster": 20,
                                                "highlight_fail": 1e-3,
                                                "highlight_failpercent": 10,
                                                "highlight_warnpercent": 5}},
                      "scenes": {"a": {"structure": {"warn_cluster": 30}}}})"),
                             "m.json");
  const golden::GoldenTolerances d = m.for_scene("other"), a = m.for_scene("a");
  CHECK(d.json.warn == 0.5);
  CHECK(d.structure.warn_cluster == 20);
  CHECK(d.structure.highlight_warnpercent == 5);
  CHECK(a.structure.warn_cluster == 30);
  CHECK(a.structure.highlight_warnpercent == 5);
  CHECK(golden::to_json(a)["structure"]["warn_cluster"] == 30);
  CHECK(golden::to_json(a)["json"]["warn"] == 0.5);
  // Absent: off.
  const golden::GoldenTolerances off =
      golden::parse_manifest(json::parse("{}"), "m").for_scene("x");
  CHECK(off.json.warn < 0);
  CHECK(off.structure.warn_cluster == 0);
  CHECK(off.structure.highlight_warnpercent < 0);
}

TEST_CASE("the sub-pixel position a port may be off by: read, reported, bounded") {
  const golden::GoldenManifest m = golden::parse_manifest(
      json::parse(R"({"default": {"structure": {"max_cluster": 40, "position": 0.125}},
                      "scenes": {"a": {"structure": {"position": 0}}}})"),
      "m.json");
  CHECK(m.for_scene("other").structure.position == 0.125);
  CHECK(m.for_scene("a").structure.position == 0);
  CHECK(golden::to_json(m.for_scene("other"))["structure"]["position"] == 0.125);
  CHECK(!golden::to_json(m.for_scene("a"))["structure"].contains("position"));
  CHECK(golden::parse_manifest(json::parse("{}"), "m").for_scene("x").structure.position == 0);
  CHECK(manifest_error(R"({"default": {"structure": {"position": 1.5}}})")
            .find("/default/structure/position: expected a fraction of a pixel") !=
        std::string::npos);
  CHECK(manifest_error(R"({"default": {"structure": {"position": -0.1}}})")
            .find("/default/structure/position") != std::string::npos);
}

TEST_CASE("compare_json: the largest share of its tolerance a float uses, and where") {
  golden::JsonTolerance t;
  t.number = {1e-4, 1e-4};
  const golden::JsonDiff d = golden::compare_json(json::parse(R"({"a": [0.5, 100.0]})"),
                                                  json::parse(R"({"a": [0.50006, 100.005]})"), t);
  CHECK(d.equal);
  // 0.5 + 6e-5: 0.6 of abs (the looser: rel * 0.5 is 5e-5); 100 + 5e-3: 0.5 of rel * 100.
  CHECK(d.max_tolerance_used == doctest::Approx(0.6).epsilon(1e-6));
  CHECK(d.max_tolerance_pointer == "/a/0");
}
