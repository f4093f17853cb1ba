// port::check_limits: what every port refuses by name before any device work.
#include <doctest/doctest.h>

#include <string>

#include "glint/port/frame_source.h"
#include "glint/port/limits.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

scene::Scene parse(const std::string& text) { return scene::parse_scene(text, "x.json"); }

// The message of the Unsupported that check_limits throws, or "" when it throws none.
std::string refusal(const scene::Scene& s, bool cpu_points) {
  try {
    port::check_limits(s, {}, cpu_points);
  } catch (const port::Unsupported& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("port limits: a scene within them passes") {
  CHECK(refusal(parse(R"({"mesh": {"procedural": "sphere"}, "highlights": {}})"), false) == "");
}

TEST_CASE("port limits: more lights or cartoon thresholds than the shaders hold, named") {
  std::string lights;
  for (int i = 0; i < 17; ++i) lights += std::string(i ? "," : "") + R"({"direction": [0, 0, 1]})";
  CHECK(refusal(parse(R"({"mesh": {"procedural": "sphere"}, "lights": [)" + lights + "]}"), true) ==
        "x.json: the port does not support more than 16 lights");
  CHECK(refusal(parse(R"({"mesh": {"procedural": "sphere"}, "material": {"ramp": {
      "thresholds": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9],
      "levels": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]}}})"),
                true) ==
        "x.json: the port does not support a cartoon ramp of more than 8 thresholds");
}

TEST_CASE("port limits: the compute search's solve, unless glint's search is used") {
  const scene::Scene exact =
      parse(R"({"mesh": {"procedural": "sphere"}, "highlights": {"solve": "exact"}})");
  CHECK(refusal(exact, false).find("\"solve\": \"exact\"") != std::string::npos);
  CHECK(refusal(exact, true) == "");
  const scene::Scene ridges =
      parse(R"({"mesh": {"procedural": "sphere"}, "highlights": {"ridges": true}})");
  CHECK(refusal(ridges, false).find("ridges") != std::string::npos);
  CHECK(refusal(ridges, true) == "");
}
