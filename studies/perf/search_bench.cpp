// studies/perf/search_bench.cpp -- the specular-point search (find_specular_points: the
// per-vertex terms, the residual bound's cull, the solves) of a procedural scene's mesh, run
// FRAMES times, so that it runs under valgrind --tool=callgrind (the glint binary does not:
// frame_bench.cpp says why). frame_bench times the base pass alone; this is the highlight
// side's search, a quarter of the 128 x 128 sphere's one-thread frame (docs/performance.md,
// session 26). Scratch tool for the search's optimisation: the mesh's analytic principal
// frames stand in for the estimated ones, and the light and eye are the scene's first light
// and camera taken as object space (the scene's transform is not applied), so its points are
// not the renderer's; the frames' values are checked on the first run only, as a prepared
// scene's are. It prints the median search time, the counts and a checksum of every
// point's bits, so that two builds can be compared. Built by CMake: build/tools/search_bench.
//
// usage: search_bench SCENE [FRAMES]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/core/vector_isa.h"
#include "glint/highlight/principal_frames.h"
#include "glint/highlight/specular_points.h"
#include "glint/mesh/procedural.h"
#include "glint/scene/scene.h"

int main(int argc, char** argv) {
  using namespace glint;
  if (argc < 2) {
    std::fprintf(stderr, "usage: search_bench SCENE [FRAMES]\n");
    return 2;
  }
  const scene::Scene sc = scene::load_scene(argv[1]);
  if (!sc.mesh.procedural) {
    std::fprintf(stderr, "search_bench: procedural scenes only\n");
    return 2;
  }
  const int frames = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
  const mesh::ProceduralMesh pm = mesh::make_procedural(*sc.mesh.procedural);
  highlight::PrincipalFrames pf;
  for (const mesh::SurfaceFrame& s : pm.truth) {
    pf.normal.push_back(s.normal), pf.e_max.push_back(s.e_max), pf.e_min.push_back(s.e_min);
    pf.kappa_max.push_back(s.kappa_max), pf.kappa_min.push_back(s.kappa_min);
  }
  highlight::ObjectLight light;
  const shading::Light& l = sc.lights.front();
  light.kind = l.kind == shading::LightKind::kPoint ? highlight::LightKind::kPoint
                                                    : highlight::LightKind::kDirectional;
  light.direction = l.direction, light.position = l.position;
  highlight::ObjectEye eye;
  eye.orthographic = sc.camera.projection == scene::Projection::kOrthographic;
  eye.position = sc.camera.position;
  eye.direction = sc.camera.position - sc.camera.target;
  highlight::SpecularPointOptions options;
  options.isa = best_vector_isa();
  ThreadPool pool(1);
  std::vector<double> ms;
  std::vector<highlight::SpecularPoint> points;
  highlight::SpecularPointStats stats;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    // The frames' values checked the first time only, as a prepared scene's are (a frame's
    // search then checks their sizes: render_frame).
    const highlight::FramesCheck check =
        i == 0 ? highlight::FramesCheck::kFull : highlight::FramesCheck::kSizesOnly;
    points = highlight::find_specular_points(pm.mesh, pf, light, eye, options, pool, &stats, check);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the points' bits
  auto mix = [&](const void* p, size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const highlight::SpecularPoint& p : points) {
    mix(&p.triangle, sizeof p.triangle), mix(&p.alpha, sizeof p.alpha);
    mix(&p.beta, sizeof p.beta), mix(&p.position, sizeof p.position);
    mix(&p.halfway, sizeof p.halfway);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("search_ms %.4f points %zu culled %lld of %lld checksum %016llx\n", ms[ms.size() / 2],
              points.size(), (long long)stats.residual_bound, (long long)stats.triangles,
              (unsigned long long)h);
  return 0;
}
