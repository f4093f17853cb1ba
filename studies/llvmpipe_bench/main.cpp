// llvmpipe_bench -- times Mesa's llvmpipe drawing one mesh with per-pixel Blinn-Phong, so that
// `glint bench` has a reference to beat (the frame-time requirement: glint's frame at
// 1024x1024 with 2 threads must take less time than llvmpipe with LP_NUM_THREADS=2 on the
// same mesh, shading, camera and size). See blinn_phong_pass.h for exactly what is drawn.
//
//   llvmpipe_bench --scene SCENE.json [--size WxH] [--frames N] [--warmup N] [--exr OUT]
//   llvmpipe_bench (--procedural knot|knot50k | --mesh FILE) [--size WxH] [--frames N]
//                  [--warmup N] [--eye X,Y,Z] [--target X,Y,Z] [--up X,Y,Z] [--fov DEG]
//                  [--near D] [--far D] [--auto-frame] [--light-dir X,Y,Z]
//                  [--albedo R,G,B] [--ka K] [--kd K] [--ks K] [--shininess N] [--exr OUT]
//
// --scene reads a glint scene with glint's own scene module (workload.h), so both renderers
// draw the same thing; --size then overrides the scene's image size. Without --scene the
// defaults are the benchmark scenes' (scenes/bench_knot.json, scenes/bench_50k.json): eye
// (0, 0, 4), target 0, up +y, fov_y 45 degrees, near 0.1, far 100; light towards (1, 1, 1)
// normalised, radiance 1; albedo (0.8, 0.3, 0.2), k_a 0.1, k_d 0.7, k_s 0.5, n 40; object
// at the origin, unrotated; 1024x1024; 5 warm-up frames then 20 timed.
//
// One frame = glClear + glDrawElements + glFinish, timed on the steady clock. After the timed
// frames one glReadPixels of the whole colour buffer is timed apart (readback_ms) and used for
// the coverage count and the optional EXR. Output: one JSON object on stdout ("frame_ms" is
// the median, as in `glint bench`). Exit codes: 0 ok, 2 bad command line or input, 1 failure
// (no EGL, renderer not llvmpipe, GL error).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <GL/glcorearb.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "glint/core/error.h"
#include "glint/image/write_image.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"
#include "llvmpipe_bench/blinn_phong_pass.h"
#include "llvmpipe_bench/workload.h"

namespace llvmpipe_bench {
namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string scene, mesh_file, procedural;
  bool size_given = false, drawing_given = false;  // drawing: mesh/camera/light/material
  int width = 1024, height = 1024, frames = 20, warmup = 5;
  Camera camera;
  bool auto_frame = false;
  DirectionalLight light;
  BlinnPhongMaterial material;
  std::string exr;
};

const char* const kUsage =
    "usage: llvmpipe_bench --scene SCENE.json [--size WxH] [--frames N] [--warmup N] [--exr OUT]\n"
    "   or: llvmpipe_bench (--procedural knot|knot50k | --mesh FILE) [--size WxH] [--frames N]\n"
    "         [--warmup N] [--eye X,Y,Z] [--target X,Y,Z] [--up X,Y,Z] [--fov DEG] [--near D]\n"
    "         [--far D] [--auto-frame] [--light-dir X,Y,Z] [--albedo R,G,B] [--ka K] [--kd K]\n"
    "         [--ks K] [--shininess N] [--exr OUT.exr]\n"
    "Times llvmpipe (set LP_NUM_THREADS) drawing the mesh with per-pixel Blinn-Phong; JSON on "
    "stdout.\n";

double parse_number(const std::string& option, const std::string& text) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value))
    throw UsageError(option + ": not a finite number: \"" + text + "\"");
  return value;
}

int parse_int(const std::string& option, const std::string& text, int min, int max) {
  const double value = parse_number(option, text);
  if (value != std::floor(value) || value < min || value > max)
    throw UsageError(option + ": want an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "], got \"" + text + "\"");
  return static_cast<int>(value);
}

glm::dvec3 parse_vec3(const std::string& option, const std::string& text) {
  glm::dvec3 v;
  size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const size_t comma = text.find(',', start);
    if ((k < 2) != (comma != std::string::npos))
      throw UsageError(option + ": want X,Y,Z, got \"" + text + "\"");
    v[k] = parse_number(option, text.substr(start, comma - start));
    start = comma + 1;
  }
  return v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  const std::map<std::string, bool> known = {
      {"--procedural", true}, {"--mesh", true},      {"--size", true},   {"--frames", true},
      {"--warmup", true},     {"--eye", true},       {"--target", true}, {"--up", true},
      {"--fov", true},        {"--near", true},      {"--far", true},    {"--auto-frame", false},
      {"--light-dir", true},  {"--albedo", true},    {"--ka", true},     {"--kd", true},
      {"--ks", true},         {"--shininess", true}, {"--exr", true},    {"--help", false},
      {"--scene", true}};
  const std::set<std::string> not_drawing = {"--scene",  "--size", "--frames",
                                             "--warmup", "--exr",  "--help"};
  for (int i = 1; i < argc; ++i) {
    std::string name = argv[i], value;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const auto it = known.find(name);
    if (it == known.end()) throw UsageError("unknown option \"" + name + "\"");
    if (it->second && value.empty()) {
      if (i + 1 >= argc) throw UsageError(name + ": missing value");
      value = argv[++i];
    }
    if (!not_drawing.count(name)) o.drawing_given = true;
    if (name == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (name == "--procedural") {
      if (value != "knot" && value != "knot50k")
        throw UsageError("--procedural: want knot or knot50k, got \"" + value + "\"");
      o.procedural = value;
    } else if (name == "--scene") {
      o.scene = value;
    } else if (name == "--mesh") {
      o.mesh_file = value;
    } else if (name == "--size") {
      const size_t x = value.find('x');
      if (x == std::string::npos) throw UsageError("--size: want WxH, got \"" + value + "\"");
      o.width = parse_int(name, value.substr(0, x), 1, 16384);
      o.height = parse_int(name, value.substr(x + 1), 1, 16384);
      o.size_given = true;
    } else if (name == "--frames") {
      o.frames = parse_int(name, value, 1, 100000);
    } else if (name == "--warmup") {
      o.warmup = parse_int(name, value, 0, 100000);
    } else if (name == "--eye") {
      o.camera.eye = parse_vec3(name, value);
    } else if (name == "--target") {
      o.camera.target = parse_vec3(name, value);
    } else if (name == "--up") {
      o.camera.up = parse_vec3(name, value);
    } else if (name == "--fov") {
      o.camera.fov_y_degrees = parse_number(name, value);
    } else if (name == "--near") {
      o.camera.near = parse_number(name, value);
    } else if (name == "--far") {
      o.camera.far = parse_number(name, value);
    } else if (name == "--auto-frame") {
      o.auto_frame = true;
    } else if (name == "--light-dir") {
      o.light.to_light = parse_vec3(name, value);
    } else if (name == "--albedo") {
      o.material.albedo = parse_vec3(name, value);
    } else if (name == "--ka") {
      o.material.k_a = parse_number(name, value);
    } else if (name == "--kd") {
      o.material.k_d = parse_number(name, value);
    } else if (name == "--ks") {
      o.material.k_s = parse_number(name, value);
    } else if (name == "--shininess") {
      o.material.shininess = parse_number(name, value);
    } else if (name == "--exr") {
      o.exr = value;
    }
  }
  if (!o.scene.empty()) {
    if (o.drawing_given)
      throw UsageError(
          "--scene takes the mesh, camera, light and material from the scene; "
          "only --size, --frames, --warmup and --exr go with it");
    return o;
  }
  if (o.mesh_file.empty() == o.procedural.empty())
    throw UsageError("give exactly one of --scene FILE, --procedural knot|knot50k, --mesh FILE");
  const Camera& c = o.camera;
  if (!(c.fov_y_degrees > 0 && c.fov_y_degrees < 180))
    throw UsageError("--fov: want degrees in (0, 180)");
  if (!(c.near > 0 && c.far > c.near)) throw UsageError("--near/--far: want 0 < near < far");
  const glm::dvec3 forward = c.target - c.eye;
  if (glm::length(forward) == 0 || glm::length(glm::cross(forward, c.up)) == 0)
    throw UsageError("--eye/--target/--up: eye equals target or up is parallel to the view");
  if (glm::length(o.light.to_light) == 0) throw UsageError("--light-dir: zero vector");
  if (!(o.material.shininess > 0)) throw UsageError("--shininess: want > 0");
  return o;
}

// The two benchmark meshes of the requirement, as scenes/bench_knot.json and
// scenes/bench_50k.json give them: the knot tube at the mesh module's default knot resolution
// (60 x 24, 2,880 faces) and the same knot at 1000 x 25 (50,000 faces).
glint::mesh::TriangleMesh load(const Options& o) {
  if (!o.mesh_file.empty()) return glint::mesh::load_mesh(o.mesh_file);
  glint::mesh::SurfaceParams params =
      glint::mesh::default_surface_params(glint::mesh::SurfaceKind::kTorusKnot);
  if (o.procedural == "knot50k") {
    params.resolution_u = 1000;
    params.resolution_v = 25;
  }
  return glint::mesh::make_procedural(params).mesh;
}

// Auto framing (--auto-frame), the rule a glint scene must copy to get the same camera:
//   c = centre of the mesh's axis-aligned bounding box (object = world space),
//   r = half the length of the box's diagonal (a sphere of radius r about c holds the mesh),
//   the view direction d = normalize(target - eye) of the given camera is kept,
//   target = c, eye = c - d * distance, with
//   distance = r / sin(alpha), alpha = atan(0.7 * tan(fov_y / 2)),
// so the bounding sphere's silhouette, seen from eye, is a disc whose diameter is exactly 70%
// of the image height (a larger fraction of the width when width < height). The mesh itself
// covers less than the disc unless it is round. up, fov_y, near and far are kept.
Camera auto_frame(const glint::mesh::TriangleMesh& mesh, Camera camera) {
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const glm::dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double radius = 0.5 * glm::length(hi - lo);
  const double alpha =
      std::atan(0.7 * std::tan(0.5 * camera.fov_y_degrees * 3.14159265358979323846 / 180.0));
  const glm::dvec3 view = glm::normalize(camera.target - camera.eye);
  camera.target = centre;
  camera.eye = centre - view * (radius / std::sin(alpha));
  return camera;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void write_exr(const std::string& path, int width, int height, const std::vector<float>& rgba) {
  glint::image::Image image(width, height, {"R", "G", "B", "A"});
  image.pixels = rgba;
  glint::image::write_exr(path, image);  // float32 ZIP, as glint's own renders
}

nlohmann::ordered_json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The workload from the scene or from the command line.
Workload workload(const Options& o) {
  Workload w;
  if (!o.scene.empty()) {
    w = workload_from_scene(o.scene);
  } else {
    w.mesh = load(o);
    w.camera = o.auto_frame ? auto_frame(w.mesh, o.camera) : o.camera;
    w.light = o.light;
    w.material = o.material;
  }
  if (o.size_given || o.scene.empty()) {
    w.width = o.width;
    w.height = o.height;
  }
  return w;
}

int run(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  const Workload w = workload(o);
  const Camera& camera = w.camera;

  // The GL port's context, surfaceless llvmpipe, without its debug output (timed as a plain
  // context is); a timing against any other renderer would compare nothing.
  glint_gl::EglContext gl(glint_gl::Platform::kSurfaceless, false);
  if (gl.renderer().find("llvmpipe") == std::string::npos)
    throw std::runtime_error("llvmpipe_bench: GL_RENDERER is \"" + gl.renderer() +
                             "\", not llvmpipe; refusing to time it (unset GALLIUM_DRIVER / "
                             "LIBGL_ALWAYS_SOFTWARE overrides?)");
  BlinnPhongPass pass(gl, w.mesh, w.width, w.height);
  pass.set_scene(w.world_from_object, camera, w.light, w.material);

  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  for (int i = 0; i < o.warmup; ++i) {
    pass.draw();
    glFinish();
  }
  std::vector<double> frame_ms;
  for (int i = 0; i < o.frames; ++i) {
    const auto start = Clock::now();
    pass.draw();
    glFinish();
    frame_ms.push_back(ms_since(start));
  }
  const auto readback_start = Clock::now();
  const std::vector<float> rgba = pass.read_rgba();
  const double readback_ms = ms_since(readback_start);

  int64_t covered = 0;  // pixels some triangle wrote (alpha 1; the clear leaves alpha 0)
  for (size_t i = 3; i < rgba.size(); i += 4) covered += rgba[i] > 0.5f;
  if (!o.exr.empty()) write_exr(o.exr, w.width, w.height, rgba);

  const char* threads = std::getenv("LP_NUM_THREADS");
  nlohmann::ordered_json report = {
      {"tool", "llvmpipe_bench"},
      {"renderer", gl.renderer()},
      {"gl_version", gl.version()},
      {"lp_num_threads",
       threads != nullptr ? nlohmann::ordered_json(threads) : nlohmann::ordered_json()},
      {"scene", o.scene.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(o.scene)},
      {"mesh", w.mesh.source},
      {"triangles", w.mesh.triangle_count()},
      {"vertices", w.mesh.vertex_count()},
      {"width", w.width},
      {"height", w.height},
      {"warmup", o.warmup},
      {"frames", o.frames},
      {"frame_ms", median(frame_ms)},
      {"frame_ms_min", *std::min_element(frame_ms.begin(), frame_ms.end())},
      {"frame_ms_max", *std::max_element(frame_ms.begin(), frame_ms.end())},
      {"frame_ms_all", frame_ms},
      {"readback_ms", readback_ms},
      {"covered_pixels", covered},
      {"camera",
       {{"eye", vec(camera.eye)},
        {"target", vec(camera.target)},
        {"up", vec(camera.up)},
        {"fov_y_degrees", camera.fov_y_degrees},
        {"near", camera.near},
        {"far", camera.far}}},
      {"light",
       {{"to_light", vec(glm::normalize(w.light.to_light))}, {"radiance", vec(w.light.radiance)}}},
      {"material",
       {{"albedo", vec(w.material.albedo)},
        {"k_a", w.material.k_a},
        {"k_d", w.material.k_d},
        {"k_s", w.material.k_s},
        {"shininess", w.material.shininess}}}};
  if (threads == nullptr)
    std::cerr << "llvmpipe_bench: warning: LP_NUM_THREADS is unset (llvmpipe uses all cores)\n";
  std::cout << report.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace llvmpipe_bench

int main(int argc, char** argv) {
  try {
    return llvmpipe_bench::run(argc, argv);
  } catch (const llvmpipe_bench::UsageError& e) {
    std::cerr << "llvmpipe_bench: " << e.what() << "\n" << llvmpipe_bench::kUsage;
    return 2;
  } catch (const glint::InputError& e) {
    std::cerr << "llvmpipe_bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
