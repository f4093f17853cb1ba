// Allocation counts, in a test program of its own: it replaces the global operator new (in
// place of glint_large_pages', which the other test programs link) with one that counts.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/mesh/adjacency.h"
#include "highlight/support.h"

namespace {
std::atomic<long> g_allocations{0};  // operator new calls, on any thread
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace glint;
using namespace glint::highlight;

namespace {

// A flat ellipsoid lit twice: one point near the rim (much curvature: a small region) and one
// at the flat pole (a large one), the small one first, so that handing projector k another's
// list (a larger list to a smaller projector is fine, the other way round it must grow) would
// show.
struct TwoRegions {
  mesh::ProceduralMesh pm = test::ellipsoid({1.0, 1.0, 0.3}, 96, 48);
  mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  PrincipalFrames frames = test::frames_from_truth(pm);
  HighlightSettings settings;
  ObjectEye eye;
  std::vector<FrameLight> lights;
  std::vector<std::vector<SpecularPoint>> points;  // per light
  size_t point_count() const { return points[0].size() + points[1].size(); }

  explicit TwoRegions(ThreadPool& pool, FootprintKind footprint = FootprintKind::kPaper) {
    settings.projector.footprint = footprint;
    eye.orthographic = true;
    eye.direction = {0, 0, 1};
    for (const glm::dvec3 direction : {glm::dvec3(1.0, 0.0, -0.7), glm::dvec3(0.0, 0.05, 1.0)}) {
      ObjectLight light;
      light.direction = direction;
      lights.push_back({int32_t(lights.size()), light, settings});
      points.push_back(find_specular_points(pm.mesh, frames, light, eye, settings.points, pool));
    }
  }
  // One frame's projectors into *out, light by light with each point's own light and the eye
  // (the traced footprint walks under them: under another light its points would lie outside
  // their regions and draw nothing), and the operator new calls it made.
  long frame(ThreadPool& pool, RestrictionWorkspaces& workspaces,
             std::vector<HighlightProjector>* out) const {
    const long before = g_allocations.load();
    for (size_t l = 0; l < lights.size(); ++l)
      make_light_projectors(pm.mesh, adjacency, points[l], lights[l], eye, pool, workspaces, out);
    return g_allocations.load() - before;
  }
};

}  // namespace

TEST_CASE("the restriction walks of a frame like the one before allocate nothing") {
  // One thread: the count of workspaces (one per walk running at once) is then fixed. The
  // traced footprint's walks (highlight/traced_footprint.h) keep their rays in fixed arrays.
  for (const FootprintKind footprint : {FootprintKind::kPaper, FootprintKind::kTraced}) {
    CAPTURE(int(footprint));
    ThreadPool pool(1);
    const TwoRegions scene(pool, footprint);
    REQUIRE(scene.point_count() == 2);
    RestrictionWorkspaces workspaces;
    std::vector<HighlightProjector> projectors;
    CHECK(scene.frame(pool, workspaces, &projectors) > 2);  // the first frame's lists: counted
    std::vector<std::vector<int32_t>> kept;
    for (const HighlightProjector& hp : projectors) kept.push_back(hp.triangles);
    REQUIRE(kept.size() == 2);
    REQUIRE(kept[1].size() > 2 * kept[0].size());  // paper: 467 and 196 triangles
    CHECK(projectors[0].trace.rays == (footprint == FootprintKind::kTraced ? 16 : 0));
    for (int frame = 1; frame <= 3; ++frame) {
      CAPTURE(frame);
      recycle_projectors(&projectors, workspaces);
      CHECK(projectors.empty());
      CHECK(scene.frame(pool, workspaces, &projectors) == 0);
      REQUIRE(projectors.size() == kept.size());
      for (size_t k = 0; k < kept.size(); ++k) CHECK(projectors[k].triangles == kept[k]);
    }
  }
}

TEST_CASE("on two threads too, once there is a workspace per thread") {
  // Which walks run at once depends on timing, so a second workspace may first be needed in
  // any frame; after that, none allocates.
  ThreadPool pool(2);
  const TwoRegions scene(pool);
  RestrictionWorkspaces workspaces;
  std::vector<HighlightProjector> projectors;
  scene.frame(pool, workspaces, &projectors);
  int quiet = 0;  // frames in a row that allocated nothing
  for (int frame = 1; frame <= 200 && quiet < 5; ++frame) {
    recycle_projectors(&projectors, workspaces);
    const long allocations = scene.frame(pool, workspaces, &projectors);
    quiet = allocations == 0 ? quiet + 1 : 0;
  }
  CHECK(quiet == 5);
}
