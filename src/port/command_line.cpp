// A port's command line and its one driver (see command_line.h).
#include "glint/port/command_line.h"

#include <iostream>
#include <optional>

#include "glint/core/args.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/image/write_image.h"
#include "glint/port/dump.h"

namespace glint::port {
namespace {

const OptionSpec kGpu{"--gpu", "", "a hardware device, not the software default"};
const OptionSpec kCpuPoints{"--cpu-points", "", "glint's point search, not the port's own"};
const OptionSpec kSize{"--size", "WxH", "override the scene's image size"};

CommandSpec render_spec(const Port& port) {
  return {"",
          "SCENE (-o OUT.exr | --dump DIR) [options]",
          "Render a scene on the port's device, as `glint render` does on the CPU: float32 RGBA "
          "EXR, optionally PNG and the dump of docs/porting.md (the candidate folder of `glint "
          "port check`).\nAlso: " +
              port.program + " bench SCENE [options], " + port.program + " info [--gpu].",
          1,
          1,
          {{"-o", "OUT.exr", "output EXR (float32 RGBA, ZIP)", false, ".exr"},
           {"--png", "OUT.png", "also write the sRGB-encoded 8-bit image", false, ".png"},
           kSize,
           {"--frame", "K", "animation frame to render (default 0)"},
           {"--frames", "A:B", "frames A..B inclusive (OUT and PNG hold a %04d-style pattern)"},
           {"--dump", "DIR", "write the port's outputs laid out like golden/NAME"},
           kGpu,
           kCpuPoints},
          port.program};
}

CommandSpec bench_spec(const Port& port) {
  return {"bench",
          "SCENE [options]",
          "Time frame 0 on the port's device: one JSON object on stdout (frame_ms, draw_ms, "
          "stages_ms, fps: medians).",
          1,
          1,
          {{"--frames", "N", "timed frames (default 20)"},
           {"--warmup", "N", "frames drawn before timing (default 5)"},
           kSize,
           kGpu,
           kCpuPoints},
          port.program};
}

CommandSpec info_spec(const Port& port) {
  return {"info",
          "[--gpu]",
          "Open the device and print its name on one line (exit 1 when there is none).",
          0,
          0,
          {kGpu},
          port.program};
}

std::pair<int, int> image_size(const Args& args, const scene::Scene& scene) {
  if (auto size = args.get("--size")) return parse_size("--size", *size);
  return {scene.image.width, scene.image.height};
}

// The scene, checked for what the port supports before any work.
scene::Scene load_supported(const Args& args, const Port& port) {
  scene::Scene scene = scene::load_scene(args.positional()[0]);
  check_limits(scene, port.limits, args.has("--cpu-points"));
  if (port.check_supported != nullptr) port.check_supported(scene, args.has("--cpu-points"));
  return scene;
}

// The device and the scene's renderer on it; the frames' points from the port's own search
// unless --cpu-points.
struct OnDevice {
  std::unique_ptr<Device> device;
  std::unique_ptr<SceneRenderer> renderer;
};
OnDevice open_device(const Args& args, const Port& port, FrameSource& source) {
  OnDevice d;
  d.device = port.open(args.has("--gpu"));
  std::cerr << port.program << ": " << d.device->description() << "\n";
  d.renderer = d.device->renderer(source);
  if (!args.has("--cpu-points") && source.scene().highlights)
    source.use_point_search(d.renderer->point_search());
  return d;
}

int run_render(const Args& args, const Port& port) {
  const std::string command = port.program;
  const auto out = args.get("-o"), png_name = args.get("--png"), dump = args.get("--dump");
  if (!out && !dump) throw UsageError(command + ": give -o OUT.exr or --dump DIR");
  const scene::Scene scene = load_supported(args, port);
  const FrameRange frames = parse_frames(args, scene.animation.frames);
  const auto [width, height] = image_size(args, scene);
  std::optional<FrameOutput> exr, png;
  if (out) exr.emplace(*out, "-o", frames, command);
  if (png_name) png.emplace(*png_name, "--png", frames, command);
  {
    OutputNames outputs(command);
    if (exr) outputs.claim(*exr, frames);
    if (png) outputs.claim(*png, frames);
    if (dump) claim_dump(outputs, *dump, frames);
    outputs.check_inputs(scene::input_files(scene));
  }

  ThreadPool pool(0);
  FrameSource source(scene, pool);
  OnDevice on = open_device(args, port, source);
  // Every output is staged and renamed into place together after the last frame.
  OutputTransaction outputs;
  if (dump) {
    const Source points = source.own_points() ? Source::kPort : Source::kReference;
    stage_scene_dump(
        outputs, *dump, source.prepared(),
        {port.program, on.device->description(), Source::kPort, points, Source::kReference});
  }
  for (int f = frames.first; f <= frames.last; ++f) {
    const Frame& frame = source.frame(f, width, height);
    const image::Image image = on.renderer->draw(frame, nullptr);
    if (exr)
      outputs.stage(exr->path(f),
                    [&](const std::filesystem::path& temp) { image::write_exr(temp, image); });
    if (png)
      outputs.stage(png->path(f),
                    [&](const std::filesystem::path& temp) { image::write_png(temp, image); });
    if (dump)
      stage_frame_dump(outputs, *dump, scene, frame.inputs, frame.projectors, image, nullptr,
                       frames.range);
    if (frames.range)
      std::cerr << command << ": frame " << f << " of " << frames.first << ".." << frames.last
                << "\n";
  }
  on.renderer.reset();
  on.device->finish();
  outputs.commit();
  return 0;
}

int run_bench(const Args& args, const Port& port) {
  const scene::Scene scene = load_supported(args, port);
  const int frames = args.get_int("--frames", 20, 1, 100000);
  const int warmup = args.get_int("--warmup", 5, 0, 100000);
  const auto [width, height] = image_size(args, scene);
  ThreadPool pool(0);
  FrameSource source(scene, pool);
  OnDevice on = open_device(args, port, source);
  BenchTimes times;
  for (int i = -warmup; i < frames; ++i) {
    const Stopwatch watch;
    const Frame& frame = source.frame(0, width, height);
    const double cpu_ms = watch.ms();
    DrawTimes t;
    on.renderer->draw(frame, &t);
    if (i >= 0) times.add(cpu_ms, t);
  }
  const std::string renderer = on.device->description();
  on.renderer.reset();
  on.device->finish();
  nlohmann::ordered_json j;
  j["scene"] = scene.path.string();
  j["renderer"] = renderer;
  j["width"] = width;
  j["height"] = height;
  j["frames"] = frames;
  j["triangles"] = source.prepared().mesh.triangle_count();
  j["vertices"] = source.prepared().mesh.vertex_count();
  j["points"] = source.own_points() ? "port" : "glint";
  j.update(times.summary());
  std::cout << j.dump(2) << "\n";
  return 0;
}

int run_info(const Args& args, const Port& port) {
  const std::unique_ptr<Device> device = port.open(args.has("--gpu"));
  const std::string description = device->description();
  device->finish();
  std::cout << description << "\n";
  return 0;
}

}  // namespace

image::Image SceneRenderer::draw(const Frame& frame, DrawTimes* times) {
  const Stopwatch watch;
  render(frame);
  const double draw_ms = watch.ms();
  image::Image image(frame.inputs.width, frame.inputs.height, {"R", "G", "B", "A"});
  read_back(image);
  if (times != nullptr) *times = {draw_ms, watch.ms() - draw_ms};
  return image;
}

void BenchTimes::add(double cpu_ms, const DrawTimes& draw) {
  cpu_.push_back(cpu_ms);
  draw_.push_back(draw.draw_ms);
  readback_.push_back(draw.readback_ms);
  total_.push_back(cpu_ms + draw.draw_ms + draw.readback_ms);
}

nlohmann::ordered_json BenchTimes::summary() const {
  const double frame_ms = median(total_);
  nlohmann::ordered_json j;
  j["frame_ms"] = frame_ms;  // CPU part, draw and read-back: what glint's frame_ms holds
  j["draw_ms"] = median(draw_);
  // The CPU's part (points finished, projectors, walks) and the read-back.
  j["stages_ms"] = {{"projectors_and_walk", median(cpu_)}, {"readback", median(readback_)}};
  j["fps"] = frame_ms > 0 ? 1000.0 / frame_ms : 0.0;
  return j;
}

int port_main(int argc, char** argv, const Port& port) {
  const std::string first = argc >= 2 ? argv[1] : "";
  try {
    const CommandSpec spec = first == "bench"  ? bench_spec(port)
                             : first == "info" ? info_spec(port)
                                               : render_spec(port);
    const Args args = Args::parse(spec, argc, argv, spec.name.empty() ? 1 : 2);
    if (args.help()) {
      std::cout << help_text(spec);
      return 0;
    }
    if (first == "bench") return run_bench(args, port);
    if (first == "info") return run_info(args, port);
    return run_render(args, port);
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {  // Unsupported too
    std::cerr << port.program << ": " << e.what() << "\n";
    return 2;
  } catch (const DeviceUnavailable& e) {
    std::cerr << port.program << ": no usable device: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << port.program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace glint::port
