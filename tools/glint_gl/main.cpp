// glint-gl -- the GLSL port of glint's renderer (OpenGL 4.5 core, headless over EGL), the
// port that `glint port check` judges against glint's goldens (docs/porting.md).
//
//   glint-gl SCENE -o OUT.exr [--png OUT.png] [--size WxH] [--frame K | --frames A:B] [--gpu]
//   glint-gl bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu]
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

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/image/write_image.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint_gl/egl_context.h"
#include "glint_gl/port_renderer.h"

namespace {

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kHelp =
    "usage: glint-gl SCENE -o OUT.exr [--png OUT.png] [--size WxH] [--frame K | --frames A:B] "
    "[--gpu]\n"
    "       glint-gl bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu]\n";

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

void parse_size(const Parsed& p, const glint::Scene& scene, int& w, int& h) {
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
// curvature, texture) and each frame's projectors with their kept triangles.
struct CpuSide {
  glint::ThreadPool pool;
  glint::PreparedScene prepared;
  glint::FrameRenderer projectors;
  explicit CpuSide(const glint::Scene& scene)
      : pool(0), prepared(glint::prepare_scene(scene, pool)), projectors(scene, prepared, pool) {}
  const std::vector<glint::highlight::HighlightProjector>& frame(int frame, int width, int height) {
    glint::FrameRequest request;
    request.frame = frame;
    request.width = width;
    request.height = height;
    request.draw = false;
    return projectors.render(request).projectors;
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int render(int argc, char** argv) {
  const Parsed p = parse(argc, argv, 1, {"-o", "--png", "--size", "--frame", "--frames"});
  if (p.positional.size() != 1) throw Usage("expected one SCENE");
  if (!p.values.count("-o")) throw Usage("missing -o OUT.exr");
  const std::string out = p.values.at("-o");
  if (!ends_with(out, ".exr")) throw Usage("-o " + out + ": the file is written as exr");
  const std::string png = p.values.count("--png") ? p.values.at("--png") : "";
  if (!png.empty() && !ends_with(png, ".png"))
    throw Usage("--png " + png + ": the file is written as png");
  if (p.values.count("--frame") && p.values.count("--frames"))
    throw Usage("--frame and --frames exclude each other");

  const glint::Scene scene = glint::load_scene(p.positional[0]);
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
  CpuSide cpu(scene);

  glint_gl::EglContext gl(p.gpu ? glint_gl::Platform::kDevice : glint_gl::Platform::kSurfaceless);
  std::cerr << "glint-gl: " << gl.renderer() << " (" << gl.version() << ")\n";
  glint_gl::PortRenderer renderer(gl, scene, cpu.prepared);
  for (int f = first; f <= last; ++f) {
    const glint::Image image = renderer.render(f, width, height, cpu.frame(f, width, height));
    glint::write_exr(range ? frame_name(out, f) : out, image);
    if (!png.empty()) glint::write_png(range ? frame_name(png, f) : png, image);
    if (range) std::cerr << "glint-gl: frame " << f << " of " << first << ".." << last << "\n";
  }
  return 0;
}

int bench(int argc, char** argv) {
  const Parsed p = parse(argc, argv, 2, {"--frames", "--warmup", "--size"});
  if (p.positional.size() != 1) throw Usage("bench: expected one SCENE");
  const glint::Scene scene = glint::load_scene(p.positional[0]);
  glint_gl::check_supported(scene);
  const int frames =
      p.values.count("--frames") ? to_int(p.values.at("--frames"), "--frames", 1, 100000) : 20;
  const int warmup =
      p.values.count("--warmup") ? to_int(p.values.at("--warmup"), "--warmup", 0, 100000) : 5;
  int width = 0, height = 0;
  parse_size(p, scene, width, height);
  CpuSide cpu(scene);
  const glint::TriangleMesh& mesh = cpu.prepared.mesh;
  glint_gl::EglContext gl(p.gpu ? glint_gl::Platform::kDevice : glint_gl::Platform::kSurfaceless);
  std::cerr << "glint-gl: " << gl.renderer() << " (" << gl.version() << ")\n";
  glint_gl::PortRenderer renderer(gl, scene, cpu.prepared);
  std::vector<double> total, draw, readback, cpu_ms;
  for (int i = -warmup; i < frames; ++i) {
    glint_gl::PortTimes t;
    const auto t0 = std::chrono::steady_clock::now();
    const auto& projectors = cpu.frame(0, width, height);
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
