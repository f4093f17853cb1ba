// studies/perf/frame_bench.cpp -- the base pass of a procedural scene (vertex stage, setup,
// binning, tiles, Phong/Gouraud/cartoon shading) timed without the CLI and without
// render_frame, so that it runs under valgrind --tool=callgrind: the glint binary links
// OpenImageIO (libhwy's start-up executes an instruction valgrind lacks) and CGAL (its
// rounding-mode self-check fails under valgrind). Scratch tool for the raster/shading
// optimisation; prints the median draw time and a checksum of the colour and depth bits, so
// that two builds can be compared without writing images. Built by CMake: build/tools/frame_bench.
//
// usage: frame_bench SCENE [WIDTH HEIGHT THREADS FRAMES]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "glint/mesh/procedural.h"
#include "glint/raster/renderer.h"
#include "glint/render/camera.h"
#include "glint/scene/scene.h"
#include "glint/shading/surface_shaders.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: frame_bench SCENE [WIDTH HEIGHT THREADS FRAMES]\n");
    return 2;
  }
  const glint::scene::Scene scene = glint::scene::load_scene(argv[1]);
  if (!scene.mesh.procedural) {
    std::fprintf(stderr, "frame_bench: procedural scenes only\n");
    return 2;
  }
  const int width = argc > 2 ? std::atoi(argv[2]) : 1024;
  const int height = argc > 3 ? std::atoi(argv[3]) : 1024;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const int frames = argc > 5 ? std::atoi(argv[5]) : 3;
  const glint::mesh::TriangleMesh mesh = glint::mesh::make_procedural(*scene.mesh.procedural).mesh;
  const glint::render::CameraMatrices camera =
      glint::render::camera_matrices(scene.camera, width, height);
  glint::shading::SurfaceUniforms u;
  u.world_from_object = glint::render::world_from_object(scene.transform, scene.animation, 0);
  u.clip_from_world = camera.clip_from_world;
  u.material = scene.material;
  u.lights = glint::shading::to_shader_lights(scene.lights);
  u.view = camera.view_point;
  const glint::shading::BaseShading base(mesh, u);
  glint::raster::DrawCall call;
  call.vertex_shader = &base.vertex_shader();
  call.pixel_shader = &base.pixel_shader();
  call.vertex_count = mesh.vertex_count();
  call.triangles = mesh.triangles.data();
  call.triangle_count = mesh.triangle_count();

  glint::ThreadPool pool(threads);
  glint::raster::Renderer renderer(pool);
  glint::raster::Framebuffer fb(width, height, scene.image.background);
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    std::fill(fb.color.begin(), fb.color.end(), scene.image.background);
    std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);
    const auto t0 = std::chrono::steady_clock::now();
    renderer.draw(call, fb);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the bits of colour and depth
  auto mix = [&](const void* p, size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  mix(fb.color.data(), fb.color.size() * sizeof(fb.color[0]));
  mix(fb.depth.data(), fb.depth.size() * sizeof(float));
  std::sort(ms.begin(), ms.end());
  std::printf("draw_ms %.3f fragments %lld checksum %016llx\n", ms[ms.size() / 2],
              (long long)renderer.stats().fragments_shaded, (unsigned long long)h);
  return 0;
}
