// The frame does not depend on the schedule: preparation (adjacency, curvature) and frames
// (specular points, projectors, vertex stage, setup, binning, tiles, resolve) give the same
// bits on 1, 2, 3 and 7 threads, and on pools whose participants wait a pseudo-random time
// before each chunk (ThreadPool's SchedulePerturbation), so that chunks finish out of order
// and on other threads than an unloaded machine shows, and on pools whose thread count
// changes from one run to the next inside a frame, as the default pool's does on a shared
// machine. A result merged in the order chunks finish, or kept per thread, fails here.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/highlight/projector_set.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

// Every frame's image and counts, prepared and drawn on `pool`.
struct Run {
  std::vector<std::vector<float>> images;
  std::vector<int64_t> counts;  // per frame: base and highlight fragments, triangles visited
};

Run render_all(const scene::Scene& scene, ThreadPool& pool, int frames) {
  Run run;
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRenderer renderer(scene, prepared, pool);
  for (int f = 0; f < frames; ++f) {
    render::FrameRequest request;
    request.frame = f;
    if (f % 2 == 1) request.aovs = {render::Aov::kZ, render::Aov::kN, render::Aov::kHighlight};
    const render::FrameResult& r = renderer.render(request);
    run.images.push_back(r.image.pixels);
    run.counts.push_back(r.stats.fragments_shaded);
    run.counts.push_back(r.highlight_stats.fragments_shaded);
    run.counts.push_back(r.triangles_visited);
  }
  return run;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

std::string scene_text(int samples) {
  return R"({"image": {"width": 192, "height": 160, "samples": )" + std::to_string(samples) +
         R"(, "background": [0.1, 0.2, 0.3, 1]},
    "camera": {"position": [0, 0.5, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
    "lights": [{"type": "directional", "direction": [0.5, 0.6, 1.0]},
               {"type": "point", "position": [-2, 1, 3], "color": [0.5, 0.4, 0.3]}],
    "material": {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7,
                 "ks": 0.3, "shininess": 20},
    "mesh": {"procedural": "torus_knot", "resolution_u": 160, "resolution_v": 24},
    "highlights": {"texture": "circle"},
    "animation": {"frames": 4, "axis": [0, 1, 0], "degrees_per_frame": 25}})";
}

}  // namespace

TEST_CASE("schedule: the same frames on 1, 2, 3, 7 threads and on perturbed schedules") {
  for (int samples : {1, 2}) {
    const scene::Scene scene = scene::parse_scene(scene_text(samples), "schedule.json");
    constexpr int kFrames = 4;
    ThreadPool one(1);
    const Run reference = render_all(scene, one, kFrames);
    int64_t highlight_fragments = 0;
    for (size_t k = 1; k < reference.counts.size(); k += 3)
      highlight_fragments += reference.counts[k];
    REQUIRE(highlight_fragments > 100);  // the highlight pass draws
    struct Case {
      int threads;
      SchedulePerturbation perturb;
    };
    const Case cases[] = {{2, {}}, {3, {}}, {7, {}}, {2, {1, 30}}, {3, {2, 30}}, {7, {3, 20}}};
    for (const Case& c : cases) {
      ThreadPool pool(c.threads, c.perturb);
      REQUIRE(pool.size() == c.threads);
      const Run run = render_all(scene, pool, kFrames);
      INFO("samples " << samples << ", threads " << c.threads << ", perturbation seed "
                      << c.perturb.seed);
      REQUIRE(run.images.size() == reference.images.size());
      for (size_t f = 0; f < run.images.size(); ++f) {
        INFO("frame " << f);
        CHECK(same_bits(run.images[f], reference.images[f]));
      }
      CHECK(run.counts == reference.counts);
    }
  }
}

TEST_CASE("schedule: the same frames when the pool's thread count switches mid-frame") {
  // SchedulePerturbation::resize: every run of the frame (each stage's, each draw's) uses a
  // pseudo-random 1 to max_size() participants, waking standby workers and sending them back
  // to sleep, with and without delays before chunks; and the default (adaptive) pool.
  const scene::Scene scene = scene::parse_scene(scene_text(2), "schedule.json");
  constexpr int kFrames = 4;
  ThreadPool one(1);
  const Run reference = render_all(scene, one, kFrames);
  struct Case {
    int threads;
    SchedulePerturbation perturb;
  };
  const Case cases[] = {{2, {5, 0, true}}, {2, {6, 20, true}}, {3, {7, 10, true}}, {0, {}}};
  for (const Case& c : cases) {
    ThreadPool pool(c.threads, c.perturb);
    const Run run = render_all(scene, pool, kFrames);
    INFO("threads " << c.threads << ", seed " << c.perturb.seed << ", " << pool.use().participants
                    << " participants in " << pool.use().runs << " pooled runs");
    if (c.perturb.resize) {
      // The count did change within the frames: runs of 1 and of more participants.
      CHECK(pool.use().participants > pool.use().runs);
      CHECK(pool.use().participants < pool.use().runs * pool.max_size());
    }
    REQUIRE(run.images.size() == reference.images.size());
    for (size_t f = 0; f < run.images.size(); ++f) {
      INFO("frame " << f);
      CHECK(same_bits(run.images[f], reference.images[f]));
    }
    CHECK(run.counts == reference.counts);
  }
}

TEST_CASE("schedule: a frame whose search runs beside the vertex stage, as a first frame's") {
  // A renderer whose last frame had at most one specular point searches beside the base draw's
  // vertex stage, on the calling thread alone, and makes its projectors there whatever it finds
  // (render_frame.cpp). Each frame of one renderer must be the bits (image, counts, projectors)
  // of a first frame, which searches on the pool: a sphere under one light (one point every
  // frame), and an ellipsoid rotating under two, the second from behind, whose frame 9 has one
  // point and frame 10 two (so that frame 10 searches beside and finds more than one).
  const std::string text =
      R"({"image": {"width": 128, "height": 112, "background": [0.1, 0.2, 0.3, 1]},
    "camera": {"position": [0, 0.5, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
    "lights": [{"type": "directional", "direction": [0.5, 0.6, 1.0]}LIGHT],
    "material": {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7,
                 "ks": 0.3, "shininess": 20},
    "mesh": {"procedural": "SHAPE"},
    "highlights": {"texture": "circle"},
    "animation": {"frames": 12, "axis": [0, 1, 0.3], "degrees_per_frame": 30}})";
  struct Case {
    const char* shape;
    const char* light;
  };
  for (const Case& c :
       {Case{"sphere", ""},
        Case{"ellipsoid", R"(, {"type": "directional", "direction": [0.2, 0.1, -1]})"}}) {
    std::string t = text;
    t.replace(t.find("SHAPE"), 5, c.shape);
    t.replace(t.find("LIGHT"), 5, c.light);
    const scene::Scene scene = scene::parse_scene(t, "beside.json");
    for (int threads : {1, 2, 3}) {
      ThreadPool pool(threads, {uint64_t(threads), threads == 3 ? 20 : 0});
      const render::PreparedScene prepared = render::prepare_scene(scene, pool);
      render::FrameRenderer renderer(scene, prepared, pool);
      size_t most = 0, fewest = SIZE_MAX;
      for (int f = 0; f < 12; ++f) {
        render::FrameRequest request;
        request.frame = f;
        const render::FrameResult& r = renderer.render(request);
        render::FrameRenderer first(scene, prepared, pool);
        const render::FrameResult& want = first.render(request);
        INFO(c.shape << ", threads " << threads << ", frame " << f);
        CHECK(same_bits(r.image.pixels, want.image.pixels));
        CHECK(r.stats.fragments_shaded == want.stats.fragments_shaded);
        CHECK(r.highlight_stats.fragments_shaded == want.highlight_stats.fragments_shaded);
        CHECK(r.triangles_visited == want.triangles_visited);
        CHECK(highlight::projectors_to_json(r.projectors) ==
              highlight::projectors_to_json(want.projectors));
        most = std::max(most, r.projectors.size()), fewest = std::min(fewest, r.projectors.size());
      }
      if (std::string(c.shape) == "sphere")
        CHECK((fewest == 1 && most == 1));
      else
        CHECK((fewest == 1 && most == 2));
    }
  }
}
