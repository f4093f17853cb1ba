// highlight::frame_projectors and the frame policy it applies: the region filter
// (keep_one_per_region) and the camera orientation of fallback frames (orient_by_camera).
#include <doctest/doctest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/curvature/principal_frame.h"
#include "glint/highlight/projector_set.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

HighlightProjector made(int32_t light, int32_t seed, double n_dot_h,
                        std::vector<int32_t> triangles) {
  HighlightProjector hp;
  hp.light = light;
  hp.point.triangle = seed;
  hp.point.n_dot_h = n_dot_h;
  hp.triangles = std::move(triangles);
  return hp;
}

std::vector<int32_t> seeds(const std::vector<HighlightProjector>& v) {
  std::vector<int32_t> s;
  for (const HighlightProjector& hp : v) s.push_back(hp.point.triangle);
  return s;
}

}  // namespace

TEST_CASE("keep_one_per_region keeps the best of each overlapping group, in order") {
  std::vector<HighlightProjector> v;
  v.push_back(made(0, 100, 0.5, {1, 2, 3}));  // another light's: before `first`, untouched
  v.push_back(made(1, 5, 0.90, {1, 2, 3}));   // region {5, 8, 30}
  v.push_back(made(1, 8, 0.95, {3, 4}));      //   its best
  v.push_back(made(1, 20, 0.99, {10, 11}));   // alone
  v.push_back(made(1, 30, 0.80, {4, 40}));    //   joins 5 through 8 (no direct overlap)
  v.push_back(made(1, 2, 0.97, {50}));        // region {2, 1}: a tie on n_dot_h ...
  v.push_back(made(1, 1, 0.97, {50, 51}));    //   ... the lower seed triangle wins
  v.push_back(made(1, 60, 0.70, {}));         // no kept triangle: overlaps nothing
  keep_one_per_region(v, 1);
  CHECK(seeds(v) == std::vector<int32_t>{100, 8, 20, 1, 60});
  CHECK(v[1].triangles == std::vector<int32_t>{3, 4});
  CHECK(v[3].triangles == std::vector<int32_t>{50, 51});

  std::vector<HighlightProjector> none;
  keep_one_per_region(none, 0);
  CHECK(none.empty());
}

// A survivor that stays where it is keeps its kept triangles (it lost them to a move onto
// itself: hl_facing_rejected's only projector drew nothing).
TEST_CASE("keep_one_per_region: a survivor in its own place keeps its triangles") {
  std::vector<HighlightProjector> v;
  v.push_back(made(0, 7, 0.9, {1, 2, 3}));  // the best of its region, and first
  v.push_back(made(0, 9, 0.5, {3, 4}));     // overlaps it: dropped
  v.push_back(made(0, 12, 0.8, {20}));      // alone: moved to index 1
  keep_one_per_region(v, 0);
  CHECK(seeds(v) == std::vector<int32_t>{7, 12});
  CHECK(v[0].triangles == std::vector<int32_t>{1, 2, 3});
  CHECK(v[1].triangles == std::vector<int32_t>{20});
}

TEST_CASE("orient_by_camera blends a fallback frame towards the camera's right") {
  mesh::TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  PrincipalFrames frames;
  SpecularPoint p;
  p.triangle = 0;
  p.alpha = 0.2, p.beta = 0.3, p.gamma = 0.5;
  p.normal = {0, 0, 1};
  p.e_max = {0, 1, 0};
  p.e_min = glm::cross(p.normal, p.e_max);
  const glm::dvec3 reference = glm::normalize(glm::dvec3(1, 0.5, 0.3));
  const glm::dvec3 f = curvature::fallback_direction(p.normal, reference);

  SpecularPoint q = p;  // no weights: every frame is the curvature's own
  orient_by_camera(mesh, frames, reference, q);
  CHECK(q.e_max == p.e_max);

  frames.anisotropy_weight = {1, 1, 1};  // clearly anisotropic: untouched
  q = p;
  orient_by_camera(mesh, frames, reference, q);
  CHECK(q.e_max == p.e_max);

  frames.anisotropy_weight = {0, 0, 0};  // the fallback frame: the camera's right exactly
  q = p;
  orient_by_camera(mesh, frames, reference, q);
  CHECK(glm::length(q.e_max - f) < 1e-15);
  CHECK(glm::length(q.e_min - glm::cross(q.normal, q.e_max)) < 1e-15);

  frames.anisotropy_weight = {0.5, 0.5, 0.5};  // half way: the bisector of e_max and f
  q = p;
  orient_by_camera(mesh, frames, reference, q);
  CHECK(std::abs(glm::dot(q.e_max, p.e_max) - glm::dot(q.e_max, f)) < 1e-12);
  CHECK(std::abs(glm::length(q.e_max) - 1) < 1e-15);
}

TEST_CASE("frame_projectors: light indices, camera orientation and the region filter") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  PrincipalFrames frames = frames_from_truth(pm);
  ThreadPool pool(2);
  RestrictionWorkspaces ws;
  std::vector<FrameLight> lights(2);
  lights[0].index = 3;
  lights[0].light.direction = {0, 0.3, 1};
  lights[1].index = 7;
  lights[1].light.direction = {1, 0.2, 0.4};
  FrameProjectorInput input;
  input.mesh = &pm.mesh;
  input.adjacency = &adj;
  input.frames = &frames;
  input.lights = lights;
  input.eye.orthographic = true;
  input.eye.direction = {0, 0, 1};

  std::vector<HighlightProjector> plain;
  FrameProjectorStats stats;
  frame_projectors(input, pool, ws, &plain, &stats);
  REQUIRE(plain.size() == 2);
  CHECK(plain[0].light == 3);
  CHECK(plain[1].light == 7);
  CHECK(stats.triangles_visited == plain[0].visited + plain[1].visited);

  // A sphere is umbilic everywhere: with weight 0 the points take the camera's right.
  frames.anisotropy_weight.assign(frames.normal.size(), 0.0);
  const glm::dvec3 reference = glm::normalize(glm::dvec3(1, 0.1, -0.2));
  input.camera_reference = reference;
  std::vector<HighlightProjector> oriented;
  frame_projectors(input, pool, ws, &oriented);
  REQUIRE(oriented.size() == 2);
  for (const HighlightProjector& hp : oriented) {
    CHECK(glm::length(hp.point.e_max - curvature::fallback_direction(hp.point.normal, reference)) <
          1e-12);
    const HighlightProjector& unturned = plain[size_t(&hp - oriented.data())];
    CHECK(hp.point.position == unturned.point.position);  // only the frame turns
    CHECK(glm::length(hp.point.e_max - unturned.point.e_max) > 1e-3);
  }

  // one_per_region is keep_one_per_region per light on what frame_projectors finds.
  input.camera_reference.reset();
  input.one_per_region = true;
  lights[1].light.direction = lights[0].light.direction;  // two lights, each one region
  std::vector<HighlightProjector> filtered;
  frame_projectors(input, pool, ws, &filtered);
  CHECK(filtered.size() == 2);  // per light, not across lights
}

TEST_CASE("frame_projectors scans the frames unless the caller validated them") {
  // A prepared scene's frames are validated once, when it is prepared, and its frames pass
  // frames_validated: the search then checks only the sizes. Any other caller gets the full
  // check, which names the vertex.
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  const PrincipalFrames good = frames_from_truth(pm);
  ThreadPool pool(2);
  RestrictionWorkspaces ws;
  std::vector<FrameLight> lights(1);
  lights[0].light.direction = {0, 0.3, 1};
  FrameProjectorInput input;
  input.mesh = &pm.mesh;
  input.adjacency = &adj;
  input.lights = lights;
  input.eye.orthographic = true;
  input.eye.direction = {0, 0, 1};
  input.frames = &good;
  std::vector<HighlightProjector> clean;
  frame_projectors(input, pool, ws, &clean);
  REQUIRE(clean.size() == 1);

  // A NaN on the far side of the sphere, away from the highlight.
  int32_t far = -1;
  for (int32_t v = 0; v < pm.mesh.vertex_count() && far < 0; ++v)
    if (pm.mesh.positions[size_t(v)].z < -0.9) far = v;
  REQUIRE(far >= 0);
  PrincipalFrames bad = good;
  bad.kappa_min[size_t(far)] = std::nan("");
  input.frames = &bad;
  std::vector<HighlightProjector> out;
  try {
    frame_projectors(input, pool, ws, &out);
    FAIL("frames not validated by the caller were not scanned");
  } catch (const InputError& e) {
    CHECK(e.place() == "principal frames: vertex " + std::to_string(far));
  }

  // Validated (the caller's promise): not scanned again, the same projectors as the clean
  // frames'; the sizes are still checked.
  input.frames_validated = true;
  out.clear();
  frame_projectors(input, pool, ws, &out);
  REQUIRE(out.size() == 1);
  CHECK(out[0].point.position == clean[0].point.position);
  CHECK(out[0].triangles == clean[0].triangles);
  bad.kappa_max.pop_back();
  CHECK_THROWS_AS(frame_projectors(input, pool, ws, &out), InputError);
}
