// glint-gl -- the GLSL port of glint's renderer (OpenGL 4.5 core, headless over EGL), the
// port that `glint port check` judges against glint's goldens (docs/porting.md).
//
//   glint-gl SCENE -o OUT.exr [--png OUT.png] [--size WxH] [--frame K | --frames A:B] [--gpu]
//            [--gpu-points PROJECTORS.json]
//   glint-gl bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu]
//   glint-gl info [--gpu]      (opens the context, prints GL_RENDERER; exit 1 if it cannot)
//
// The command line is `glint render`'s for what the port supports; `bench` prints the JSON
// keys of `glint bench` that apply (frame_ms, draw_ms, fps, ...). The GL renderer string goes
// to stderr. EGL platform: Mesa's surfaceless llvmpipe by default, EGL_EXT_platform_device
// (a GPU) with --gpu.
// Exit codes: 0 success; 1 no EGL / GL 4.5, or a GL error; 2 bad usage or input, or a scene
// feature the port lacks (named; never a silently different image).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/curvature/principal_frame.h"
#include "glint/image/write_image.h"
#include "glint/render/camera.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint_gl/egl_context.h"
#include "glint_gl/gpu_points.h"
#include "glint_gl/port_renderer.h"

namespace {

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kHelp =
    "usage: glint-gl SCENE -o OUT.exr [--png OUT.png] [--size WxH] [--frame K | --frames A:B] "
    "[--gpu] [--gpu-points PROJECTORS.json]\n"
    "       glint-gl bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu]\n"
    "       glint-gl info [--gpu]\n";

// "--name value" or "--name=value"; flags take no value.
struct Parsed {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  bool gpu = false;
};

Parsed parse(int argc, char** argv, int first, const std::vector<std::string>& value_options) {
  Parsed p;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--gpu") {
      p.gpu = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-') {
      std::string value;
      bool inline_value = false;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        inline_value = true;
      }
      if (std::find(value_options.begin(), value_options.end(), a) == value_options.end())
        throw Usage("unknown option " + a);
      if (!inline_value) {
        if (i + 1 >= argc) throw Usage(a + ": missing value");
        value = argv[++i];
      }
      if (p.values.count(a)) throw Usage(a + " given twice");
      p.values[a] = value;
      continue;
    }
    p.positional.push_back(a);
  }
  return p;
}

int to_int(const std::string& s, const std::string& what, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi)
    throw Usage(what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], not \"" + s + "\"");
  return int(v);
}

void parse_size(const Parsed& p, const glint::scene::Scene& scene, int& w, int& h) {
  w = scene.image.width;
  h = scene.image.height;
  const auto it = p.values.find("--size");
  if (it == p.values.end()) return;
  const auto x = it->second.find('x');
  if (x == std::string::npos) throw Usage("--size takes WxH");
  w = to_int(it->second.substr(0, x), "--size width", 1, 16384);
  h = to_int(it->second.substr(x + 1), "--size height", 1, 16384);
}

bool ends_with(std::string s, const std::string& ext) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.size() >= ext.size() && s.compare(s.size() - ext.size(), ext.size(), ext) == 0;
}

// Expands one %d / %0Nd conversion.
std::string frame_name(const std::string& pattern, int frame) {
  const auto pos = pattern.find('%');
  size_t end = pos + 1;
  while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end]))) ++end;
  if (pos == std::string::npos || end >= pattern.size() || pattern[end] != 'd' ||
      pattern.find('%', end) != std::string::npos)
    throw Usage("with --frames, the output name must hold exactly one %d or %0Nd");
  const int width = end > pos + 1 ? std::atoi(pattern.substr(pos + 1, end - pos - 1).c_str()) : 0;
  std::string digits = std::to_string(frame);
  if (int(digits.size()) < width) digits.insert(0, size_t(width) - digits.size(), '0');
  return pattern.substr(0, pos) + digits + pattern.substr(end + 1);
}

// glint's CPU side of a frame, as the paper keeps it on the CPU: the prepared scene (mesh,
// render normals, curvature field, highlight texture) and each frame's projectors with their
// kept triangles, from highlight::frame_projectors. The frame's object-space eye, lights and
// camera reference are the port's own set-up (in double, from the scene). With --gpu-points
// the maximum specular points come from the port's compute shader instead (gpu_points.h),
// and glint's orientation, projectors, restriction walks and region filter follow on them.
class FrameSetUp {
 public:
  explicit FrameSetUp(const glint::scene::Scene& scene)
      : scene_(scene), pool(0), prepared(glint::render::prepare_scene(scene, pool)) {}
  ~FrameSetUp() { glint::highlight::recycle_projectors(&out_, walks_); }

  // Switches the point search to the port's compute shader (the scene must have highlights).
  void use_gpu_points(glint_gl::EglContext& gl) {
    const glint::scene::HighlightDesc& d = *scene_.highlights;
    if (d.settings.points.solve != glint::highlight::SpecularSolve::kLinear)
      throw glint_gl::Unsupported(scene_.path.string() +
                                  ": --gpu-points does not support \"solve\": \"exact\"");
    if (d.settings.points.ridges)
      throw glint_gl::Unsupported(scene_.path.string() + ": --gpu-points does not support ridges");
    gpu_.emplace(gl, prepared.mesh);
  }

  const std::vector<glint::highlight::HighlightProjector>& frame(int frame) {
    using namespace glint;
    highlight::recycle_projectors(&out_, walks_);
    if (!scene_.highlights) return out_;
    const scene::HighlightDesc& desc = *scene_.highlights;
    const render::HighlightResources& res = *prepared.highlights;
    const glm::dmat4 object_from_world =
        glm::inverse(render::world_from_object(scene_.transform, scene_.animation, frame));
    const glm::dmat3 dir(object_from_world);
    const scene::CameraDesc& c = scene_.camera;
    highlight::FrameProjectorInput in;
    in.mesh = &prepared.mesh;
    in.adjacency = &res.adjacency;
    in.frames = &res.curvature;
    in.eye.orthographic = c.projection == scene::Projection::kOrthographic;
    in.eye.position = glm::dvec3(object_from_world * glm::dvec4(c.position, 1.0));
    in.eye.direction = glm::normalize(dir * glm::normalize(c.position - c.target));
    if (!desc.fallback_reference_given)
      in.camera_reference =
          glm::normalize(dir * glm::normalize(glm::cross(c.target - c.position, c.up)));
    in.one_per_region = desc.one_per_region;
    lights_.clear();
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
      if (!desc.light_enabled[i]) continue;
      const shading::Light& l = scene_.lights[i];
      highlight::FrameLight fl;
      fl.index = int32_t(i);
      if (l.kind == shading::LightKind::kPoint) {
        fl.light.kind = highlight::LightKind::kPoint;
        fl.light.position = glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0));
      } else {
        fl.light.kind = highlight::LightKind::kDirectional;
        fl.light.direction = glm::normalize(dir * l.direction);
      }
      fl.settings = desc.settings;
      if (desc.light_projector[i]) fl.settings.projector = *desc.light_projector[i];
      if (desc.radius_bound == scene::HighlightDesc::RadiusBound::kMesh)
        fl.settings.projector.radius_bound = res.mesh_radius;
      if (desc.radius_bound == scene::HighlightDesc::RadiusBound::kBall)
        fl.settings.projector.radius_bound = res.curvature.radius_used;
      lights_.push_back(fl);
    }
    in.lights = lights_;
    if (!gpu_) {
      highlight::frame_projectors(in, pool, walks_, &out_);
      return out_;
    }
    // The same steps as frame_projectors, with the points from the compute shader.
    for (const highlight::FrameLight& fl : lights_) {
      std::vector<highlight::SpecularPoint> points =
          gpu_->find(res.curvature, fl.light, in.eye, fl.settings.points);
      if (in.camera_reference)
        for (highlight::SpecularPoint& p : points)
          highlight::orient_by_camera(prepared.mesh, res.curvature, *in.camera_reference, p);
      const size_t first = out_.size();
      highlight::make_light_projectors(prepared.mesh, res.adjacency, points, fl, in.eye, pool,
                                       walks_, &out_);
      if (in.one_per_region) highlight::keep_one_per_region(out_, first);
    }
    return out_;
  }

 private:
  const glint::scene::Scene& scene_;

 public:
  glint::ThreadPool pool;
  const glint::render::PreparedScene prepared;

 private:
  std::optional<glint_gl::GpuPointSearch> gpu_;
  glint::highlight::RestrictionWorkspaces walks_;
  std::vector<glint::highlight::FrameLight> lights_;
  std::vector<glint::highlight::HighlightProjector> out_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int render(int argc, char** argv) {
  const Parsed p =
      parse(argc, argv, 1, {"-o", "--png", "--size", "--frame", "--frames", "--gpu-points"});
  if (p.positional.size() != 1) throw Usage("expected one SCENE");
  if (!p.values.count("-o")) throw Usage("missing -o OUT.exr");
  const std::string out = p.values.at("-o");
  if (!ends_with(out, ".exr")) throw Usage("-o " + out + ": the file is written as exr");
  const std::string png = p.values.count("--png") ? p.values.at("--png") : "";
  if (!png.empty() && !ends_with(png, ".png"))
    throw Usage("--png " + png + ": the file is written as png");
  if (p.values.count("--frame") && p.values.count("--frames"))
    throw Usage("--frame and --frames exclude each other");

  const glint::scene::Scene scene = glint::scene::load_scene(p.positional[0]);
  glint_gl::check_supported(scene);
  int first = 0, last = 0;
  const bool range = p.values.count("--frames") != 0;
  if (p.values.count("--frame"))
    first = last = to_int(p.values.at("--frame"), "--frame", 0, scene.animation.frames - 1);
  if (range) {
    const std::string r = p.values.at("--frames");
    const auto colon = r.find(':');
    if (colon == std::string::npos) throw Usage("--frames takes A:B");
    first = to_int(r.substr(0, colon), "--frames A", 0, scene.animation.frames - 1);
    last = to_int(r.substr(colon + 1), "--frames B", first, scene.animation.frames - 1);
  }
  int width = 0, height = 0;
  parse_size(p, scene, width, height);
  if (range) {  // names are checked before any work
    frame_name(out, first);
    if (!png.empty()) frame_name(png, first);
  }
  FrameSetUp cpu(scene);

  glint_gl::EglContext gl(p.gpu ? glint_gl::Platform::kDevice : glint_gl::Platform::kSurfaceless);
  std::cerr << "glint-gl: " << gl.renderer() << " (" << gl.version() << ")\n";
  glint_gl::PortRenderer renderer(gl, scene, cpu.prepared);
  const std::string points_json = p.values.count("--gpu-points") ? p.values.at("--gpu-points") : "";
  if (!points_json.empty() && range)
    throw Usage("--gpu-points writes one frame's projectors: use --frame");
  if (!points_json.empty() && !ends_with(points_json, ".json"))
    throw Usage("--gpu-points " + points_json + ": the file is written as json");
  if (!points_json.empty()) {
    if (!scene.highlights)
      throw Usage("--gpu-points: " + scene.path.string() + " has no highlights");
    cpu.use_gpu_points(gl);
  }
  for (int f = first; f <= last; ++f) {
    const auto& projectors = cpu.frame(f);
    const glint::image::Image image = renderer.render(f, width, height, projectors);
    if (!points_json.empty())
      glint::write_text_atomically(points_json,
                                   glint::highlight::projectors_to_json(projectors).dump(2) + "\n");
    glint::image::write_exr(range ? frame_name(out, f) : out, image);
    if (!png.empty()) glint::image::write_png(range ? frame_name(png, f) : png, image);
    if (range) std::cerr << "glint-gl: frame " << f << " of " << first << ".." << last << "\n";
  }
  return 0;
}

int bench(int argc, char** argv) {
  const Parsed p = parse(argc, argv, 2, {"--frames", "--warmup", "--size"});
  if (p.positional.size() != 1) throw Usage("bench: expected one SCENE");
  const glint::scene::Scene scene = glint::scene::load_scene(p.positional[0]);
  glint_gl::check_supported(scene);
  const int frames =
      p.values.count("--frames") ? to_int(p.values.at("--frames"), "--frames", 1, 100000) : 20;
  const int warmup =
      p.values.count("--warmup") ? to_int(p.values.at("--warmup"), "--warmup", 0, 100000) : 5;
  int width = 0, height = 0;
  parse_size(p, scene, width, height);
  FrameSetUp cpu(scene);
  const glint::mesh::TriangleMesh& mesh = cpu.prepared.mesh;
  glint_gl::EglContext gl(p.gpu ? glint_gl::Platform::kDevice : glint_gl::Platform::kSurfaceless);
  std::cerr << "glint-gl: " << gl.renderer() << " (" << gl.version() << ")\n";
  glint_gl::PortRenderer renderer(gl, scene, cpu.prepared);
  std::vector<double> total, draw, readback, cpu_ms;
  for (int i = -warmup; i < frames; ++i) {
    glint_gl::PortTimes t;
    const auto t0 = std::chrono::steady_clock::now();
    const auto& projectors = cpu.frame(0);
    const double points_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    renderer.render(0, width, height, projectors, &t);
    if (i < 0) continue;
    cpu_ms.push_back(points_ms);
    total.push_back(points_ms + t.draw_ms + t.readback_ms);
    if (i < 0) continue;
    total.push_back(t.draw_ms + t.readback_ms);
    draw.push_back(t.draw_ms);
    readback.push_back(t.readback_ms);
  }
  nlohmann::ordered_json j;
  j["scene"] = scene.path.string();
  j["renderer"] = gl.renderer();
  j["width"] = width;
  j["height"] = height;
  j["frames"] = frames;
  j["triangles"] = mesh.triangle_count();
  j["vertices"] = mesh.vertex_count();
  j["frame_ms"] = median(total);  // CPU side, draw and read-back: what glint's frame_ms holds
  j["draw_ms"] = median(draw);    // clear, passes, glFinish
  // The CPU's part (specular points, projectors, walks: glint's own code) and the GPU's.
  j["stages_ms"] = {{"projectors_and_walk", median(cpu_ms)}, {"readback", median(readback)}};
  j["fps"] = median(total) > 0 ? 1000.0 / median(total) : 0.0;
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
      std::cout << kHelp;
      return 0;
    }
    if (argc >= 2 && std::string(argv[1]) == "bench") return bench(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "info") {
      const Parsed p = parse(argc, argv, 2, {});
      glint_gl::EglContext gl(p.gpu ? glint_gl::Platform::kDevice
                                    : glint_gl::Platform::kSurfaceless);
      std::cout << gl.renderer() << " (" << gl.version() << ")\n";
      return 0;
    }
    return render(argc, argv);
  } catch (const Usage& e) {
    std::cerr << "glint-gl: " << e.what() << "\n" << kHelp;
    return 2;
  } catch (const glint_gl::Unsupported& e) {
    std::cerr << "glint-gl: " << e.what() << "\n";
    return 2;
  } catch (const glint::InputError& e) {
    std::cerr << "glint-gl: " << e.what() << "\n";
    return 2;
  } catch (const glint_gl::GlUnavailable& e) {
    std::cerr << "glint-gl: no usable OpenGL: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "glint-gl: " << e.what() << "\n";
    return 1;
  }
}
