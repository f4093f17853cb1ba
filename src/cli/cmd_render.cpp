// glint render -- render a scene (one frame or a range) to float EXR, optionally PNG.
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "cli/memory_budget.h"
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
        {"--max-memory", "BYTES",
         "refuse a run needing more (512M, 8G; default 3/4 of the machine's memory)"},
    }};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A printf pattern with one integer conversion (%d, %04d, %6d), checked once.
struct FramePattern {
  std::string before, after;
  bool zero_pad = false;
  size_t width = 0;
};

FramePattern parse_frame_pattern(const std::string& pattern, const char* option) {
  const auto pos = pattern.find('%');
  if (pos == std::string::npos || pattern.find('%', pos + 1) != std::string::npos)
    throw UsageError(std::string("glint render: ") + option +
                     " must hold exactly one %d-style pattern with --frames");
  size_t end = pos + 1;
  FramePattern p;
  if (end < pattern.size() && pattern[end] == '0') p.zero_pad = true, ++end;
  const size_t digits = end;
  while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end]))) ++end;
  if (end >= pattern.size() || pattern[end] != 'd')
    throw UsageError(std::string("glint render: ") + option + ": expected %d or %0Nd");
  // A file name holds at most 255 bytes: a wider field can only be a mistake.
  if (end - digits > 3 || (end > digits && std::stoul(pattern.substr(digits, end - digits)) > 255))
    throw UsageError(std::string("glint render: ") + option + ": field width over 255");
  p.width = end > digits ? std::stoul(pattern.substr(digits, end - digits)) : 0;
  p.before = pattern.substr(0, pos);
  p.after = pattern.substr(end + 1);
  return p;
}

// The pattern with `frame` in it, never truncated (frames are >= 0).
std::string frame_path(const FramePattern& p, int frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < p.width) digits.insert(0, p.width - digits.size(), p.zero_pad ? '0' : ' ');
  return p.before + digits + p.after;
}

// A path as the file system will resolve it, for comparing outputs with each other and
// with inputs (symbolic links in the existing part followed).
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto r = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
  return ec ? std::filesystem::absolute(p).lexically_normal() : r;
}

int run(const Args& args) {
  const auto out = args.get("-o");
  if (!out) throw UsageError("glint render: -o OUT.exr is required");
  const Scene scene = load_scene(args.positional()[0]);
  FrameRequest request;
  if (auto size = args.get("--size"))
    std::tie(request.width, request.height) = parse_size("--size", *size);
  if (auto aovs = args.get("--aov")) {
    request.aovs = split(*aovs, ',');
    std::set<std::string> seen;
    for (const auto& a : request.aovs)
      if (!seen.insert(a).second) throw UsageError("glint render: --aov: " + a + " given twice");
  }
  int first = args.get_int("--frame", 0, 0, 1000000), last = first;
  const bool range = args.has("--frames");
  if (range) {
    if (args.has("--frame")) throw UsageError("glint render: give --frame or --frames, not both");
    std::tie(first, last) = parse_frame_range("--frames", *args.get("--frames"));
  }
  const auto png = args.get("--png");
  const auto dump = args.get("--dump");

  // Every output of the run, by frame, named and checked before any work: no two the same
  // file, none an input, none an existing directory.
  std::optional<FramePattern> exr_pattern, png_pattern;
  if (range) {
    exr_pattern = parse_frame_pattern(*out, "-o");
    if (png) png_pattern = parse_frame_pattern(*png, "--png");
  }
  if (last >= scene.animation.frames)
    throw UsageError("glint render: " + std::string(range ? "--frames" : "--frame") + ": frame " +
                     std::to_string(last) + " is past the scene's last frame (" +
                     std::to_string(scene.animation.frames) + " frame" +
                     (scene.animation.frames == 1 ? "" : "s") + ", 0 to " +
                     std::to_string(scene.animation.frames - 1) + ")");
  auto exr_name = [&](int f) { return range ? frame_path(*exr_pattern, f) : *out; };
  auto png_name = [&](int f) { return range ? frame_path(*png_pattern, f) : *png; };
  auto projectors_name = [&](int f) {
    return std::filesystem::path(*dump) /
           (range ? "projectors_" + frame_path({"", "", true, 4}, f) + ".json" : "projectors.json");
  };
  {
    std::map<std::filesystem::path, std::string> outputs;  // resolved path -> what it is
    auto claim = [&](const std::filesystem::path& p, const std::string& what) {
      const auto [it, fresh] = outputs.emplace(resolved(p), what);
      if (!fresh)
        throw UsageError("glint render: " + what + " and " + it->second + " are the same file " +
                         p.string());
      std::error_code ec;
      if (std::filesystem::is_directory(p, ec))
        throw UsageError("glint render: " + what + " " + p.string() + " is a directory");
    };
    for (int f = first; f <= last; ++f) {
      const std::string frame = range ? " (frame " + std::to_string(f) + ")" : "";
      claim(exr_name(f), "-o" + frame);
      if (png) claim(png_name(f), "--png" + frame);
      if (dump) claim(projectors_name(f), "--dump's projectors" + frame);
    }
    if (dump) {
      claim(std::filesystem::path(*dump) / "curvature.csv", "--dump's curvature.csv");
      claim(std::filesystem::path(*dump) / "curvature_summary.json",
            "--dump's curvature_summary.json");
    }
    std::vector<std::pair<std::filesystem::path, std::string>> inputs = {{scene.path, "the scene"}};
    if (!scene.mesh.file.empty()) inputs.push_back({scene.mesh.file, "the mesh"});
    if (scene.highlights && !scene.highlights->texture.file.empty())
      inputs.push_back({scene.highlights->texture.file, "the highlight texture"});
    for (const auto& [p, what] : inputs)
      if (auto it = outputs.find(resolved(p)); it != outputs.end())
        throw UsageError("glint render: " + it->second + " would overwrite " + what + " " +
                         p.string());
  }

  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  // Refuse what would not fit before allocating any of it.
  {
    const std::uint64_t budget = memory_budget(args, "render");
    const int width = request.width > 0 ? request.width : scene.image.width;
    const int height = request.height > 0 ? request.height : scene.image.height;
    require_within_budget(
        "render",
        estimate_render_memory(width, height, scene.image.samples, request.aovs, pool.size()),
        budget, args.has("--max-memory"));
  }
  const PreparedScene prepared = prepare_scene(scene, pool);
  if (!prepared.load_report.warning.empty())
    std::cerr << "glint render: " << scene.mesh.file.string()
              << ": warning: " << prepared.load_report.warning << "\n";
  if (dump && !prepared.highlights)
    throw UsageError("glint render: --dump needs a scene with a \"highlights\" section");

  // All outputs of the run are written to temporaries and renamed into place together at the
  // end: a run that fails at any frame replaces none of them (core/atomic_file.h).
  OutputTransaction outputs;
  if (dump) {
    const std::filesystem::path dir = *dump;
    outputs.stage_text(dir / "curvature.csv",
                       curvature_csv(prepared.mesh, prepared.highlights->curvature));
    outputs.stage_text(dir / "curvature_summary.json",
                       curvature_summary(prepared.highlights->curvature).dump(2) + "\n");
  }
  FrameRenderer renderer(scene, prepared, pool);
  for (int frame = first; frame <= last; ++frame) {
    request.frame = frame;
    const FrameResult& result = renderer.render(request);
    const std::string exr = exr_name(frame);
    outputs.stage(exr, [&](const std::filesystem::path& temp) { write_exr(temp, result.image); });
    if (png)
      outputs.stage(png_name(frame),
                    [&](const std::filesystem::path& temp) { write_png(temp, result.image); });
    if (dump) {
      nlohmann::json j = highlight::projectors_to_json(result.projectors);
      j["scene"] = scene.path.string();
      j["frame"] = frame;
      outputs.stage_text(projectors_name(frame), j.dump(2) + "\n");
    }
    if (range)
      std::cerr << "glint render: frame " << frame << " (" << frame - first + 1 << "/"
                << last - first + 1 << ") " << result.times.total << " ms -> " << exr << "\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace
const Command kRenderCommand{&kSpec, run};
}  // namespace glint::cli
