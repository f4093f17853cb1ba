// port::frame_uniforms and the point search's host side (port/device_data.h): the numbers both
// ports' shaders read, from a frame's inputs. (Their bytes' layout is checked against glint-vk's
// SPIR-V by "vk: uniform layouts"; the images they make, by "port: check" and "vk: check".)
#include <doctest/doctest.h>

#include <glm/geometric.hpp>

#include "glint/port/device_data.h"
#include "glint/port/frame_uniforms.h"
#include "glint/render/frame_inputs.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

// A directional light of length 5 (the block holds L normalised), a point light, a ramp of two
// thresholds (the block pads the rest: thresholds with 0, levels with 1), an animated object.
const char* const kScene = R"({
  "image": {"width": 40, "height": 30}, "camera": {"position": [0, 1, 5]},
  "lights": [{"direction": [0, 3, 4], "color": [0.5, 0.25, 1]},
             {"type": "point", "position": [-3, 1, 4], "color": [1, 0.5, 0.25]}],
  "material": {"shading": "cartoon", "albedo": [0.8, 0.35, 0.5], "ka": 0.2, "kd": 0.6,
               "ks": 0.4, "shininess": 12, "cartoon_specular": true,
               "ramp": {"thresholds": [0.2, 0.7], "levels": [0.1, 0.5, 0.9]}},
  "mesh": {"procedural": "sphere", "resolution_u": 8, "resolution_v": 4},
  "animation": {"degrees_per_frame": 20, "frames": 3}})";

glm::vec3 vec3(const glm::dvec3& v) { return glm::vec3(v); }

}  // namespace

TEST_CASE("port kit: the frame's uniform block from the frame's inputs") {
  const scene::Scene scene = scene::parse_scene(kScene, "uniforms.json");
  ThreadPool pool(1);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  const render::FrameInputs in = render::frame_inputs(scene, prepared, 2, 40, 30);
  const port::FrameUniforms u = port::frame_uniforms(scene, in);

  CHECK(u.clip_from_object == glm::mat4(in.camera.clip_from_world * in.world_from_object));
  CHECK(u.world_from_object == glm::mat4(in.world_from_object));
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(in.world_from_object)));
  for (int k = 0; k < 3; ++k)
    CHECK(u.normal_from_object[k] == glm::vec4(glm::vec3(normal[k]), 0.0f));

  REQUIRE(u.light_count == 2);
  CHECK(u.light_point[0].value == 0);
  CHECK(u.light_vector[0].value == vec3(glm::normalize(in.lights[0].world.direction)));
  CHECK(glm::length(u.light_vector[0].value) == doctest::Approx(1.0));
  CHECK(u.light_color[0].value == glm::vec3(0.5f, 0.25f, 1.0f));
  CHECK(u.light_point[1].value == 1);
  CHECK(u.light_vector[1].value == vec3(in.lights[1].world.position));
  CHECK(u.light_color[1].value == glm::vec3(1.0f, 0.5f, 0.25f));
  for (int i = 2; i < port::kMaxLights; ++i) CHECK(u.light_color[i].value == glm::vec3(0.0f));

  CHECK(u.orthographic == 0);
  CHECK(u.eye_world == vec3(in.camera.view_point.eye));
  CHECK(u.albedo == glm::vec3(0.8f, 0.35f, 0.5f));
  CHECK(u.k_a == 0.2f);
  CHECK(u.k_d == 0.6f);
  CHECK(u.k_s == 0.4f);
  CHECK(u.shininess == 12.0f);
  CHECK(u.cartoon_specular == 1);
  REQUIRE(u.ramp_count == 2);
  const float thresholds[port::kMaxRampThresholds] = {0.2f, 0.7f};
  for (int i = 0; i < port::kMaxRampThresholds; ++i)
    CHECK(u.ramp_threshold[i].value == thresholds[i]);
  const float levels[port::kMaxRampThresholds + 1] = {0.1f, 0.5f, 0.9f, 1, 1, 1, 1, 1, 1};
  for (int i = 0; i <= port::kMaxRampThresholds; ++i) CHECK(u.ramp_level[i].value == levels[i]);
}

namespace {

// A device search that hands the kit fixed results and keeps the parameters it was given.
class FakeDeviceSearch final : public port::DevicePointSearch {
 public:
  explicit FakeDeviceSearch(std::vector<glm::vec4> results)
      : DevicePointSearch(int32_t(results.size())), results_(std::move(results)) {}
  std::vector<port::SearchUniforms> given;

 private:
  const glm::vec4* dispatch(const port::SearchUniforms& search) override {
    given.push_back(search);
    return results_.data();
  }
  std::vector<glm::vec4> results_;
};

}  // namespace

TEST_CASE("port kit: a device search's parameters, and its results as candidates") {
  highlight::ObjectLight point;
  point.kind = highlight::LightKind::kPoint;
  point.position = {1, 2, 3};
  highlight::ObjectLight directional;
  directional.direction = {0, 0.6, 0.8};
  highlight::ObjectEye eye;
  eye.position = {4, 5, 6};
  highlight::ObjectEye orthographic;
  orthographic.orthographic = true;
  orthographic.direction = {0, 0, 1};
  highlight::SpecularPointOptions options;
  options.barycentric_eps = 0.125;
  options.max_relative_residual = 0.25;
  options.rank_threshold = 0.5;

  // Per triangle (alpha, beta, relative residual, 1 for a candidate): the candidates in
  // triangle order, the others left out.
  FakeDeviceSearch search(
      {{0.1f, 0.2f, 0.01f, 1}, {0, 0, 0, 0}, {0.5f, 0.25f, 0, 0}, {0.3f, 0.3f, 0.02f, 1}});
  std::vector<highlight::PointCandidate> out = {{9, 0, 0, 0, false}};  // appended to
  search.find_candidates(point, eye, options, out);
  search.find_candidates(directional, orthographic, options, out);

  REQUIRE(search.given.size() == 2);
  const port::SearchUniforms& a = search.given[0];
  CHECK(a.light_vector == glm::vec4(1, 2, 3, 1));  // w = 1: a position
  CHECK(a.eye_vector == glm::vec4(4, 5, 6, 0));    // w = 0: the eye's position
  CHECK(a.limits == glm::vec4(0.125f, 0.25f, 0.5f, 0));
  CHECK(a.triangle_count == 4);
  const port::SearchUniforms& b = search.given[1];
  CHECK(b.light_vector == glm::vec4(0, 0.6f, 0.8f, 0));  // w = 0: the direction to the light
  CHECK(b.eye_vector == glm::vec4(0, 0, 1, 1));          // w = 1: the direction to the eye

  REQUIRE(out.size() == 5);
  CHECK(out[1].triangle == 0);
  CHECK(out[1].alpha == double(0.1f));
  CHECK(out[1].beta == double(0.2f));
  CHECK(out[1].relative_residual == double(0.01f));
  CHECK(out[2].triangle == 3);
  CHECK_FALSE(out[2].ridge);
  CHECK(out[4].triangle == 3);
}
