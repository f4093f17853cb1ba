// glint-vk -- the Vulkan 1.3 port of glint's renderer (headless, SPIR-V), the second port that
// `glint port check` judges against glint's goldens (docs/porting.md).
//
//   glint-vk SCENE -o OUT.exr [--png OUT.png] [--size WxH] [--frame K] [--gpu] [--no-validation]
//            [--gpu-points PROJECTORS.json]
//   glint-vk bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu] [--validation]
//   glint-vk info [--gpu] [--no-validation]   (opens the device, prints it; exit 1 if it cannot)
//
// The device: Mesa's lavapipe by default, the first non-CPU device with --gpu. Validation
// (VK_LAYER_KHRONOS_validation with synchronization validation, any message failing the run)
// is on for render and info unless --no-validation, off for bench's timings unless
// --validation. Outputs are committed together after the device was closed cleanly.
// Exit codes: 0 success; 1 no usable Vulkan, a failed call or a validation message; 2 bad
// usage or input, or a scene feature the port lacks (named; never a silently different image).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/args.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/image/write_image.h"
#include "glint/scene/scene.h"
#include "vk/interim_frame.h"
#include "vk/vk_context.h"
#include "vk/vk_renderer.h"

namespace {

using glint::Args;
using glint::CommandSpec;
using glint::UsageError;

const CommandSpec kRender{
    "",
    "SCENE -o OUT.exr [options]",
    "render a scene's frame with the Vulkan port",
    1,
    1,
    {{"-o", "OUT.exr", "the frame, float32 RGBA EXR", false, ".exr"},
     {"--png", "OUT.png", "also an sRGB PNG", false, ".png"},
     {"--size", "WxH", "override the scene's size"},
     {"--frame", "K", "frame K of the animation (default 0)"},
     {"--gpu", "", "the first non-CPU Vulkan device instead of lavapipe"},
     {"--gpu-points", "PROJECTORS.json",
      "the points from the port's compute shader; their projectors as JSON", false, ".json"},
     {"--no-validation", "", "without the Khronos validation layer"}},
    "glint-vk"};
const CommandSpec kBench{"bench",
                         "SCENE [options]",
                         "time the port's frames (JSON on stdout)",
                         1,
                         1,
                         {{"--frames", "N", "timed frames (default 20)"},
                          {"--warmup", "N", "untimed frames first (default 5)"},
                          {"--size", "WxH", "override the scene's size"},
                          {"--gpu", "", "the first non-CPU Vulkan device"},
                          {"--validation", "", "time with the validation layer on"}},
                         "glint-vk"};
const CommandSpec kInfo{"info",
                        "[options]",
                        "open the device and print it",
                        0,
                        0,
                        {{"--gpu", "", "the first non-CPU Vulkan device"},
                         {"--no-validation", "", "without the Khronos validation layer"}},
                        "glint-vk"};

glint_vk::ContextOptions context_options(const Args& a, bool validation) {
  glint_vk::ContextOptions o;
  o.device = a.has("--gpu") ? glint_vk::DeviceChoice::kGpu : glint_vk::DeviceChoice::kCpu;
  o.validation = validation;
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int render(int argc, char** argv) {
  const Args a = Args::parse(kRender, argc, argv, 1);
  if (a.help()) return std::cout << glint::help_text(kRender), 0;
  if (!a.has("-o")) throw UsageError("glint-vk: missing -o OUT.exr");
  const glint::scene::Scene scene = glint::scene::load_scene(a.positional()[0]);
  glint_vk::check_supported(scene);
  const int frame = a.get_int("--frame", 0, 0, scene.animation.frames - 1);
  int width = scene.image.width, height = scene.image.height;
  if (auto s = a.get("--size")) std::tie(width, height) = glint::parse_size("--size", *s);

  const auto points_json = a.get("--gpu-points");
  if (points_json) {
    if (!scene.highlights) throw UsageError("glint-vk: --gpu-points: the scene has no highlights");
    const glint::highlight::SpecularPointOptions& o = scene.highlights->settings.points;
    if (o.solve != glint::highlight::SpecularSolve::kLinear || o.ridges)
      throw glint_vk::Unsupported(scene.path.string() +
                                  ": --gpu-points supports the linear solve without ridges only");
  }

  glint_vk::FrameSource cpu(scene);
  glint::image::Image image;
  std::string projectors;
  glint_vk::VulkanContext vk(context_options(a, !a.has("--no-validation")));
  std::cerr << "glint-vk: " << vk.description() << "\n";
  {
    std::optional<glint_vk::VkPointSearch> search;
    if (points_json) cpu.use_point_search(&search.emplace(vk, cpu.prepared.mesh));
    glint_vk::VkRenderer renderer(vk, scene, cpu.prepared);
    const auto& frame_projectors = cpu.frame(frame);
    image = renderer.render(frame, width, height, frame_projectors);
    if (points_json)
      projectors = glint::highlight::projectors_to_json(frame_projectors).dump(2) + "\n";
  }
  vk.close();  // a validation message on the way out fails the run before anything is written
  glint::OutputTransaction outputs;
  outputs.stage(*a.get("-o"), [&](const auto& p) { glint::image::write_exr(p, image); });
  if (auto png = a.get("--png"))
    outputs.stage(*png, [&](const auto& p) { glint::image::write_png(p, image); });
  if (points_json) outputs.stage_text(*points_json, projectors);
  outputs.commit();
  return 0;
}

int bench(int argc, char** argv) {
  const Args a = Args::parse(kBench, argc, argv, 2);
  if (a.help()) return std::cout << glint::help_text(kBench), 0;
  const glint::scene::Scene scene = glint::scene::load_scene(a.positional()[0]);
  glint_vk::check_supported(scene);
  const int frames = a.get_int("--frames", 20, 1, 100000);
  const int warmup = a.get_int("--warmup", 5, 0, 100000);
  int width = scene.image.width, height = scene.image.height;
  if (auto s = a.get("--size")) std::tie(width, height) = glint::parse_size("--size", *s);
  glint_vk::FrameSource cpu(scene);
  glint_vk::VulkanContext vk(context_options(a, a.has("--validation")));
  std::cerr << "glint-vk: " << vk.description() << "\n";
  std::vector<double> total, draw, readback, cpu_ms;
  {
    glint_vk::VkRenderer renderer(vk, scene, cpu.prepared);
    for (int i = -warmup; i < frames; ++i) {
      glint_vk::PortTimes t;
      const auto t0 = std::chrono::steady_clock::now();
      const auto& projectors = cpu.frame(0);
      const double points_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      renderer.render(0, width, height, projectors, &t);
      if (i < 0) continue;
      cpu_ms.push_back(points_ms);
      total.push_back(points_ms + t.draw_ms + t.readback_ms);
      draw.push_back(t.draw_ms);
      readback.push_back(t.readback_ms);
    }
  }
  vk.close();
  nlohmann::ordered_json j;
  j["scene"] = scene.path.string();
  j["renderer"] = vk.description();
  j["width"] = width;
  j["height"] = height;
  j["frames"] = frames;
  j["triangles"] = cpu.prepared.mesh.triangle_count();
  j["vertices"] = cpu.prepared.mesh.vertex_count();
  j["frame_ms"] = median(total);  // CPU side, draw and read-back: what glint's frame_ms holds
  j["draw_ms"] = median(draw);    // recording, passes, resolve, the fence
  j["stages_ms"] = {{"projectors_and_walk", median(cpu_ms)}, {"readback", median(readback)}};
  j["fps"] = median(total) > 0 ? 1000.0 / median(total) : 0.0;
  std::cout << j.dump(2) << "\n";
  return 0;
}

int info(int argc, char** argv) {
  const Args a = Args::parse(kInfo, argc, argv, 2);
  if (a.help()) return std::cout << glint::help_text(kInfo), 0;
  glint_vk::VulkanContext vk(context_options(a, !a.has("--no-validation")));
  const std::string d = vk.description();
  vk.close();
  std::cout << d << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string first = argc >= 2 ? argv[1] : "";
    if (first == "bench") return bench(argc, argv);
    if (first == "info") return info(argc, argv);
    return render(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n" << glint::help_text(kRender);
    return 2;
  } catch (const glint_vk::Unsupported& e) {
    std::cerr << "glint-vk: " << e.what() << "\n";
    return 2;
  } catch (const glint::InputError& e) {
    std::cerr << "glint-vk: " << e.what() << "\n";
    return 2;
  } catch (const glint_vk::VkUnavailable& e) {
    std::cerr << "glint-vk: no usable Vulkan: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "glint-vk: " << e.what() << "\n";
    return 1;
  }
}
