// glint render -- render a scene (one frame or a range) to float EXR, optionally PNG.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/curvature/curvature_report.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/write_image.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "render",
    "SCENE -o OUT.exr [options]",
    "Render a scene to a float32 RGBA EXR (ZIP), and optionally its sRGB PNG.\n"
    "With --frames A:B, OUT (and PNG) must hold a printf pattern such as %04d.",
    1,
    1,
    {
        {"-o", "OUT.exr", "output EXR (float32 RGBA + AOV channels, ZIP)", false, ".exr"},
        {"--png", "OUT.png", "also write the sRGB-encoded 8-bit image", false, ".png"},
        {"--threads", "N", "worker threads (default: all cores); output is identical for any N"},
        {"--size", "WxH", "override the scene's image size"},
        {"--frame", "K", "animation frame to render (default 0)"},
        {"--frames", "A:B", "render frames A..B inclusive (progress on stderr)"},
        {"--aov", "LIST", "extra channels, comma-separated: Z, N, mask, highlight"},
        {"--dump", "DIR",
         "write projectors.json (per frame) and the curvature field (docs/porting.md)"},
    }};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Expands a printf pattern with one integer conversion (%d, %04d, ...).
std::string frame_path(const std::string& pattern, int frame, const char* option) {
  const auto pos = pattern.find('%');
  if (pos == std::string::npos || pattern.find('%', pos + 1) != std::string::npos)
    throw UsageError(std::string("glint render: ") + option +
                     " must hold exactly one %d-style pattern with --frames");
  size_t end = pos + 1;
  while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end]))) ++end;
  if (end >= pattern.size() || pattern[end] != 'd')
    throw UsageError(std::string("glint render: ") + option + ": expected %d or %0Nd");
  char buf[32];
  std::snprintf(buf, sizeof buf, ("%" + pattern.substr(pos + 1, end - pos - 1) + "d").c_str(),
                frame);
  return pattern.substr(0, pos) + buf + pattern.substr(end + 1);
}

int run(const Args& args) {
  const auto out = args.get("-o");
  if (!out) throw UsageError("glint render: -o OUT.exr is required");
  const Scene scene = load_scene(args.positional()[0]);
  FrameRequest request;
  if (auto size = args.get("--size"))
    std::tie(request.width, request.height) = parse_size("--size", *size);
  if (auto aovs = args.get("--aov")) request.aovs = parse_aovs(split(*aovs, ','));
  int first = args.get_int("--frame", 0, 0, 1000000), last = first;
  const bool range = args.has("--frames");
  if (range) {
    if (args.has("--frame")) throw UsageError("glint render: give --frame or --frames, not both");
    std::tie(first, last) = parse_frame_range("--frames", *args.get("--frames"));
  }
  const auto png = args.get("--png");
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  const PreparedScene prepared = prepare_scene(scene, pool);
  if (!prepared.load_report.warning.empty())
    std::cerr << "glint render: " << scene.mesh.file.string()
              << ": warning: " << prepared.load_report.warning << "\n";
  const auto dump = args.get("--dump");
  if (dump) {
    if (!prepared.highlights)
      throw UsageError("glint render: --dump needs a scene with a \"highlights\" section");
    const std::filesystem::path dir = *dump;
    write_text_atomically(dir / "curvature.csv",
                          curvature_csv(prepared.mesh, prepared.highlights->curvature));
    write_text_atomically(dir / "curvature_summary.json",
                          curvature_summary(prepared.highlights->curvature).dump(2) + "\n");
  }
  FrameRenderer renderer(scene, prepared, pool);
  for (int frame = first; frame <= last; ++frame) {
    request.frame = frame;
    const FrameResult& result = renderer.render(request);
    const std::string exr = range ? frame_path(*out, frame, "-o") : *out;
    // The EXR is renamed into place only after the PNG is written: a run that fails at any
    // point replaces neither.
    write_atomically(exr, [&](const std::filesystem::path& temp) {
      write_exr(temp, result.image);
      if (png) write_png(range ? frame_path(*png, frame, "--png") : *png, result.image);
    });
    if (dump) {
      nlohmann::json j = highlight::projectors_to_json(result.projectors);
      j["scene"] = scene.path.string();
      j["frame"] = frame;
      char name[64];
      std::snprintf(name, sizeof name, range ? "projectors_%04d.json" : "projectors.json", frame);
      write_text_atomically(std::filesystem::path(*dump) / name, j.dump(2) + "\n");
    }
    if (range)
      std::cerr << "glint render: frame " << frame << " (" << frame - first + 1 << "/"
                << last - first + 1 << ") " << result.times.total << " ms -> " << exr << "\n";
  }
  return 0;
}

}  // namespace
const Command kRenderCommand{&kSpec, run};
}  // namespace glint::cli
