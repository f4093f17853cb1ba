// glint render -- render a scene (one frame or a range) to float EXR, optionally PNG.
#include <algorithm>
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
#include "glint/image/write_image.h"
#include "glint/port/dump.h"
#include "glint/render/frame_inputs.h"
#include "glint/render/memory_estimate.h"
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
        {"--threads", "N",
         "worker threads (default: one a core, and up to 2 more while other processes keep cores "
         "busy); output is identical for any N"},
        {"--size", "WxH", "override the scene's image size"},
        {"--frame", "K", "animation frame to render (default 0)"},
        {"--frames", "A:B", "render frames A..B inclusive (progress on stderr)"},
        {"--aov", "LIST", "extra channels, comma-separated: Z, N, mask, highlight"},
        {"--dump", "DIR",
         "write what a port needs, laid out like golden/NAME (docs/porting.md, the schema)"},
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

int run(const Args& args) {
  const auto out = args.get("-o");
  if (!out) throw UsageError("glint render: -o OUT.exr is required");
  const scene::Scene scene = scene::load_scene(
      args.positional()[0], json_limits(scene::scene_json_limits(), memory_budget(args, "render")));
  render::FrameRequest request;
  if (auto size = args.get("--size"))
    std::tie(request.width, request.height) = parse_size("--size", *size);
  std::vector<std::string> aov_names;
  if (auto aovs = args.get("--aov")) {
    aov_names = split(*aovs, ',');
    std::set<std::string> seen;
    for (const auto& a : aov_names)
      if (!seen.insert(a).second) throw UsageError("glint render: --aov: " + a + " given twice");
    request.aovs = render::parse_aovs(aov_names);
  }
  const FrameRange frames = parse_frames(args, scene.animation.frames);
  const auto png_name = args.get("--png");
  const auto dump = args.get("--dump");

  // Every output of the run, by frame, named and checked before any work: no two the same
  // file, none an input, none an existing directory.
  const FrameOutput exr(*out, "-o", frames, "glint render");
  std::optional<FrameOutput> png;
  if (png_name) png.emplace(*png_name, "--png", frames, "glint render");
  {
    OutputNames outputs("glint render");
    outputs.claim(exr, frames);
    if (png) outputs.claim(*png, frames);
    if (dump) port::claim_dump(outputs, *dump, frames);
    outputs.check_inputs(scene::input_files(scene));
  }

  ThreadPool pool(args.get_int("--threads", 0, 1, 256));

  warn_thread_shortfall(pool, "render");
  // Refuse what would not fit before allocating any of it.
  {
    const MemoryBudget budget = memory_budget(args, "render");
    const int width = request.width > 0 ? request.width : scene.image.width;
    const int height = request.height > 0 ? request.height : scene.image.height;
    std::vector<std::string> estimated_aovs = aov_names;  // and the dump's coverage, below
    if (dump && scene.highlights &&
        std::find(aov_names.begin(), aov_names.end(), "highlight") == aov_names.end())
      estimated_aovs.push_back("highlight");
    require_within_budget(
        "render",
        estimate_render_memory(width, height, scene.image.samples, estimated_aovs, pool.max_size(),
                               render::estimate_scene_memory(scene, pool.max_size())),
        budget);
  }
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  if (!prepared.load_report.warning.empty())
    std::cerr << "glint render: " << scene.mesh.file.string()
              << ": warning: " << prepared.load_report.warning << "\n";

  // All outputs of the run are written to temporaries and renamed into place together at the
  // end: a run that fails at any frame replaces none of them (core/atomic_file.h).
  OutputTransaction outputs;
  if (dump)
    port::stage_scene_dump(outputs, *dump, prepared,
                           {"glint", "", port::Source::kReference, port::Source::kReference,
                            port::Source::kReference});
  // The dump's highlight.exr is the highlight coverage of the same frame, drawn in the same
  // pass: the highlight AOV, one more after those asked for (split off again) unless asked for.
  const bool coverage = dump && prepared.highlights;
  const int channels = 4 + int(request.aovs.size());
  int coverage_channel = -1;
  if (coverage) {
    const auto asked = std::find(request.aovs.begin(), request.aovs.end(), render::Aov::kHighlight);
    coverage_channel = 4 + int(asked - request.aovs.begin());
    if (asked == request.aovs.end()) request.aovs.push_back(render::Aov::kHighlight);
  }
  const bool split = coverage_channel == channels;
  render::FrameRenderer renderer(scene, prepared, pool);
  for (int frame = frames.first; frame <= frames.last; ++frame) {
    request.frame = frame;
    const render::FrameResult& result = renderer.render(request);
    const image::Image image =
        split ? image::select_channels(result.image, 0, channels) : image::Image();
    const image::Image& frame_image = split ? image : result.image;
    const std::string exr_path = exr.path(frame);
    outputs.stage(exr_path,
                  [&](const std::filesystem::path& temp) { image::write_exr(temp, frame_image); });
    if (png)
      outputs.stage(png->path(frame), [&](const std::filesystem::path& temp) {
        image::write_png(temp, frame_image);
      });
    if (dump) {
      const render::FrameInputs inputs =
          render::frame_inputs(scene, prepared, frame, result.image.width, result.image.height);
      const image::Image highlight =
          coverage ? image::select_channels(result.image, coverage_channel, coverage_channel + 1)
                   : image::Image();
      port::stage_frame_dump(outputs, *dump, scene, inputs, result.projectors, frame_image,
                             coverage ? &highlight : nullptr, frames.range);
    }
    if (frames.range)
      std::cerr << "glint render: frame " << frame << " (" << frame - frames.first + 1 << "/"
                << frames.last - frames.first + 1 << ") " << result.times.total << " ms -> "
                << exr_path << "\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace
const Command kRenderCommand{&kSpec, run};
}  // namespace glint::cli
