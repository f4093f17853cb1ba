// Projector tracking between frames: continued, appeared, vanished, split, merged, and the
// 180-degree frame alignment.
#include <doctest/doctest.h>

#include <cmath>

#include "glint/highlight/tracking.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

HighlightProjector at(glm::dvec3 p, int32_t light = 0, double half = 0.1) {
  HighlightProjector hp;
  hp.light = light;
  hp.point.position = p;
  hp.projector.point = hp.projector.centre = p;
  hp.projector.half_right = hp.projector.half_up = half;
  hp.tracking_size = half;
  return hp;
}

}  // namespace

TEST_CASE("tracking: continued, appeared, vanished, split, merged") {
  // previous: A at 0, B at 1, C at 2 and D at 2.15 (two close highlights); E of light 1.
  const std::vector<HighlightProjector> prev = {at({0, 0, 0}), at({1, 0, 0}), at({2, 0, 0}),
                                                at({2.15, 0, 0}), at({5, 0, 0}, 1)};
  // current: A moved a little; B split in two; C and D merged; E's light has a projector at
  // E's place but of light 0 (must not match E); one new highlight far away.
  const std::vector<HighlightProjector> cur = {at({0.05, 0, 0}), at({0.9, 0, 0}),  at({1.12, 0, 0}),
                                               at({2.08, 0, 0}), at({5, 0, 0}, 0), at({9, 0, 0})};
  const TrackingResult r = track_projectors(prev, cur);
  CHECK(r.parent == std::vector<int32_t>{0, 1, 1, 3, -1, -1});
  CHECK(r.child == std::vector<int32_t>{0, 1, 3, 3, -1});
  CHECK(r.continued == std::vector<std::pair<int32_t, int32_t>>{{0, 0}, {1, 1}, {3, 3}});
  CHECK(r.appeared == std::vector<int32_t>{4, 5});
  CHECK(r.vanished == std::vector<int32_t>{4});
  CHECK(r.split == std::vector<int32_t>{1});
  CHECK(r.merged == std::vector<int32_t>{3});
}

TEST_CASE("tracking: the gate counts in eq. 8's size, not in the drawn box's") {
  // A traced box half eq. 8's size: the point moves 0.15, within 2 x eq. 8's 0.1 (the same
  // highlight) but beyond 2 x the drawn 0.05. Both footprints must see one continued track.
  std::vector<HighlightProjector> prev = {at({0, 0, 0})}, cur = {at({0.15, 0, 0})};
  for (HighlightProjector* hp : {&prev[0], &cur[0]})
    hp->projector.half_right = hp->projector.half_up = 0.05;
  const TrackingResult r = track_projectors(prev, cur);
  CHECK(r.continued == std::vector<std::pair<int32_t, int32_t>>{{0, 0}});
  CHECK(r.appeared.empty());
  CHECK(r.vanished.empty());
  // And a box twice eq. 8's does not widen the gate: 0.25 is beyond 2 x 0.1.
  cur = {at({0.25, 0, 0})};
  for (HighlightProjector* hp : {&prev[0], &cur[0]})
    hp->projector.half_right = hp->projector.half_up = 0.2;
  const TrackingResult far = track_projectors(prev, cur);
  CHECK(far.continued.empty());
  CHECK(far.appeared == std::vector<int32_t>{0});
  CHECK(far.vanished == std::vector<int32_t>{0});
}

TEST_CASE("tracking a highlight over a turning light on a sphere, with frame alignment") {
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  ThreadPool pool(1);
  RestrictionWorkspaces ws;
  ObjectEye eye;
  eye.orthographic = true;
  eye.direction = {0, 0, 1};
  std::vector<HighlightProjector> prev;
  for (int frame = 0; frame < 10; ++frame) {
    const double a = 0.05 * frame;
    std::vector<ObjectLight> lights(1);
    lights[0].direction = {std::sin(a), 0.3, std::cos(a)};
    auto cur = all_projectors(pm.mesh, adj, frames_from_truth(pm), lights, eye, {}, pool, ws);
    REQUIRE(cur.size() == 1);
    if (frame > 0) {
      const TrackingResult r = track_projectors(prev, cur);
      CHECK(r.continued.size() == 1);
      CHECK(r.appeared.empty());
      CHECK(r.vanished.empty());
      // Pretend the curvature estimate flipped the sign: alignment turns it back.
      cur[0].projector.right = -cur[0].projector.right;
      cur[0].projector.up = -cur[0].projector.up;
      align_with_previous(prev, r, &cur);
      CHECK(glm::dot(cur[0].projector.right, prev[0].projector.right) > 0);
      CHECK(glm::distance(glm::cross(cur[0].projector.right, cur[0].projector.up),
                          cur[0].projector.axis) < 1e-12);
    }
    prev = cur;
  }
}

TEST_CASE("footprint_step: size change and centre moves in the previous box's half-sizes") {
  Projector a;  // right x, up y, 0.2 by 0.1, centred on its point at the origin
  a.half_right = 0.2;
  a.half_up = 0.1;
  Projector b = a;
  b.point = {0.1, 0, 0};      // the maximum point moved 0.1 along right ...
  b.centre = {0.1, 0.05, 0};  // ... and the box's centre 0.05 off it along up
  b.half_right = 0.25;        // 1.25 times wider (0.25) ...
  b.half_up = 0.05;           // ... and half as tall (1.0): the larger counts
  b.right = -a.right;         // turned by 180 degrees: not a jump
  b.up = -a.up;
  const FootprintStep s = footprint_step(a, b);
  CHECK(s.half_size_change == doctest::Approx(1.0));
  CHECK(s.centre_move == doctest::Approx(std::sqrt(0.5)));  // (0.5, 0.5) half-sizes
  CHECK(s.offset_move == doctest::Approx(0.5));             // 0.05 of half_up 0.1
  // Shrinking by a factor counts as growing by it.
  CHECK(footprint_step(b, a).half_size_change == doctest::Approx(1.0));
  const FootprintStep still = footprint_step(a, a);
  CHECK(still.half_size_change == 0);
  CHECK(still.centre_move == 0);
  CHECK(still.offset_move == 0);
  CHECK(s.drawing == StepDrawing::kBoth);
  CHECK(still.drawing == StepDrawing::kBoth);
}

TEST_CASE("footprint_step: a step to or from a box that draws nothing is counted as such") {
  // The traced footprint's empty box (half-sizes 0 at its point, highlight/projector.h): its
  // size change is undefined, not infinite; the step starts or stops drawing.
  Projector drawn;
  drawn.half_right = 0.2;
  drawn.half_up = 0.1;
  Projector empty;
  empty.point = empty.centre = {0.01, 0, 0};
  empty.half_right = empty.half_up = empty.half_depth = 0;
  REQUIRE(draws(drawn));
  REQUIRE_FALSE(draws(empty));
  const FootprintStep stops = footprint_step(drawn, empty), starts = footprint_step(empty, drawn),
                      neither = footprint_step(empty, empty);
  CHECK(stops.drawing == StepDrawing::kStops);
  CHECK(starts.drawing == StepDrawing::kStarts);
  CHECK(neither.drawing == StepDrawing::kNeither);
  for (const FootprintStep& s : {stops, starts, neither}) {
    CHECK(s.half_size_change == 0);
    CHECK(s.centre_move == 0);
    CHECK(s.offset_move == 0);
  }
}
