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
#include "glint/mesh/write_ply.h"
#include "glint/render/camera.h"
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
        {"--threads", "N", "worker threads (default: all cores); output is identical for any N"},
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

// --dump DIR (docs/porting.md, "One schema"): DIR is laid out like golden/NAME, so that
// `glint port check --candidate PARENT` reads it as it is. Frame-independent files:
//   mesh.ply        the mesh as the renderer indexes it (face k = triangle id k), with the
//                   render normals (nx ny nz) and, for scenes with highlights, the curvature
//                   field per vertex (curvature_nx.., kappa_max, kappa_min, emax_*, emin_*,
//                   anisotropy_weight)
//   curvature.json  curvature_summary (scenes with highlights), as in golden/NAME
// Per frame (with --frames: the name gets _%04d before the extension):
//   image.exr       the frame as -o writes it (RGBA, then the --aov channels)
//   highlight.exr   scenes with highlights, no --aov: the coverage, as in golden/NAME
//   projectors.json projectors_to_json, as in golden/NAME (scenes with highlights)
//   frame.json      the frame's matrices, eye and lights (object and world space)
std::string dump_name(const std::string& stem, const std::string& ext, bool range, int frame) {
  if (!range) return stem + ext;
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%04d", frame);
  return stem + buf + ext;
}

nlohmann::json rows(const glm::dmat4& m) {  // row-major: rows[r][c] = m[c][r]
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) out.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return out;
}

nlohmann::json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

std::string as_relative(const std::filesystem::path& p) {
  return p.is_absolute() ? std::filesystem::proximate(p).generic_string() : p.generic_string();
}

// The dump's mesh.ply, written to `path` (the transaction's temporary).
void write_dump_mesh(const std::filesystem::path& path, const render::PreparedScene& prepared) {
  std::vector<std::pair<std::string, std::vector<double>>> fields;
  if (prepared.highlights) {
    const curvature::CurvatureField& f = prepared.highlights->curvature;
    auto component = [](const std::vector<glm::dvec3>& v, int k) {
      std::vector<double> out(v.size());
      for (size_t i = 0; i < v.size(); ++i) out[i] = v[i][k];
      return out;
    };
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      fields.emplace_back(std::string("curvature_n") + axes[k], component(f.normal, k));
    fields.emplace_back("kappa_max", f.kappa_max);
    fields.emplace_back("kappa_min", f.kappa_min);
    for (int k = 0; k < 3; ++k)
      fields.emplace_back(std::string("emax_") + axes[k], component(f.e_max, k));
    for (int k = 0; k < 3; ++k)
      fields.emplace_back(std::string("emin_") + axes[k], component(f.e_min, k));
    fields.emplace_back("anisotropy_weight", f.anisotropy_weight);
  }
  mesh::write_ply(path, prepared.mesh, fields);
}

nlohmann::json dump_frame(const scene::Scene& scene, const render::PreparedScene& prepared,
                          int frame, int width, int height) {
  const render::CameraMatrices camera = render::camera_matrices(scene.camera, width, height);
  const glm::dmat4 world_from_object_m =
      render::world_from_object(scene.transform, scene.animation, frame);
  const glm::dmat4 object_from_world = glm::inverse(world_from_object_m);
  const glm::dmat3 object_from_world_dir(object_from_world);
  // The same expressions as FrameRenderer::find_projectors (render_frame.cpp): the eye and
  // the lights as the highlight stage sees them.
  nlohmann::json eye = {{"orthographic", camera.view_point.orthographic}};
  if (camera.view_point.orthographic)
    eye["direction"] = vec3(glm::normalize(object_from_world_dir * camera.view_point.to_eye)),
    eye["direction_world"] = vec3(camera.view_point.to_eye);
  else
    eye["position"] = vec3(glm::dvec3(object_from_world * glm::dvec4(camera.view_point.eye, 1.0))),
    eye["position_world"] = vec3(camera.view_point.eye);
  nlohmann::json lights = nlohmann::json::array();
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const shading::Light& l = scene.lights[i];
    nlohmann::json j = {{"light", i},
                        {"color", {l.color.r, l.color.g, l.color.b}},
                        {"highlights", scene.highlights && prepared.highlights &&
                                           scene.highlights->light_enabled[i]}};
    if (l.kind == shading::LightKind::kPoint)
      j["kind"] = "point",
      j["position"] = vec3(glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0))),
      j["position_world"] = vec3(l.position);
    else
      j["kind"] = "directional",
      j["direction"] = vec3(glm::normalize(object_from_world_dir * l.direction)),
      j["direction_world"] = vec3(l.direction);
    lights.push_back(j);
  }
  const scene::CameraDesc& c = scene.camera;
  nlohmann::json j = {{"version", 1},
                      {"scene", as_relative(scene.path)},
                      {"frame", frame},
                      {"width", width},
                      {"height", height},
                      {"world_from_object", rows(world_from_object_m)},
                      {"object_from_world", rows(object_from_world)},
                      {"view_from_world", rows(camera.view_from_world)},
                      {"clip_from_view", rows(camera.clip_from_view)},
                      {"clip_from_world", rows(camera.clip_from_world)},
                      {"eye", eye},
                      {"lights", lights}};
  if (prepared.highlights) {
    j["camera_right_object"] = vec3(glm::normalize(
        object_from_world_dir * glm::normalize(glm::cross(c.target - c.position, c.up))));
    j["mesh_radius"] = prepared.highlights->mesh_radius;
  }
  return j;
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
      if (dump)
        for (const char* stem : {"projectors.json", "frame.json", "image.exr", "highlight.exr"}) {
          const std::string name = stem;
          const auto dot = name.find('.');
          claim(std::filesystem::path(*dump) /
                    dump_name(name.substr(0, dot), name.substr(dot), range, f),
                "--dump's " + name + frame);
        }
    }
    if (dump) {
      claim(std::filesystem::path(*dump) / "mesh.ply", "--dump's mesh.ply");
      claim(std::filesystem::path(*dump) / "curvature.json", "--dump's curvature.json");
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

  warn_thread_shortfall(pool, "render");
  // Refuse what would not fit before allocating any of it.
  {
    const MemoryBudget budget = memory_budget(args, "render");
    const int width = request.width > 0 ? request.width : scene.image.width;
    const int height = request.height > 0 ? request.height : scene.image.height;
    require_within_budget(
        "render",
        estimate_render_memory(width, height, scene.image.samples, aov_names, pool.size(),
                               render::estimate_scene_memory(scene, pool.size())),
        budget);
  }
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  if (!prepared.load_report.warning.empty())
    std::cerr << "glint render: " << scene.mesh.file.string()
              << ": warning: " << prepared.load_report.warning << "\n";

  // All outputs of the run are written to temporaries and renamed into place together at the
  // end: a run that fails at any frame replaces none of them (core/atomic_file.h).
  OutputTransaction outputs;
  if (dump) {
    // A scene without highlights dumps what applies to it (mesh, frame), not an error.
    const std::filesystem::path dir = *dump;
    outputs.stage(dir / "mesh.ply",
                  [&](const std::filesystem::path& temp) { write_dump_mesh(temp, prepared); });
    if (prepared.highlights)
      outputs.stage_text(
          dir / "curvature.json",
          curvature::curvature_summary(prepared.highlights->curvature).dump(2) + "\n");
  }
  render::FrameRenderer renderer(scene, prepared, pool);
  for (int frame = first; frame <= last; ++frame) {
    request.frame = frame;
    const render::FrameResult& result = renderer.render(request);
    const double frame_ms = result.times.total;  // `result` is reused by the dump's coverage
    const std::string exr = exr_name(frame);
    outputs.stage(exr,
                  [&](const std::filesystem::path& temp) { image::write_exr(temp, result.image); });
    if (png)
      outputs.stage(png_name(frame), [&](const std::filesystem::path& temp) {
        image::write_png(temp, result.image);
      });
    if (dump) {
      const std::filesystem::path dir = *dump;
      const int width = result.image.width, height = result.image.height;
      if (prepared.highlights)
        outputs.stage_text(dir / dump_name("projectors", ".json", range, frame),
                           highlight::projectors_to_json(result.projectors).dump(2) + "\n");
      outputs.stage_text(dir / dump_name("frame", ".json", range, frame),
                         dump_frame(scene, prepared, frame, width, height).dump(2) + "\n");
      outputs.stage(
          dir / dump_name("image", ".exr", range, frame),
          [&](const std::filesystem::path& temp) { image::write_exr(temp, result.image); });
      if (prepared.highlights && request.aovs.empty()) {
        // The golden's coverage file: the highlight AOV of the same frame, alone.
        render::FrameRequest coverage = request;
        coverage.aovs = {render::Aov::kHighlight};
        const render::FrameResult& with = renderer.render(coverage);
        const int c = with.image.channel_index("highlight");
        image::Image h;
        h.width = width, h.height = height, h.channels = {"highlight"};
        h.pixels.resize(size_t(width) * size_t(height));
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) h.at(x, y, 0) = with.image.at(x, y, c);
        outputs.stage(dir / dump_name("highlight", ".exr", range, frame),
                      [&](const std::filesystem::path& temp) { image::write_exr(temp, h); });
      }
    }
    if (range)
      std::cerr << "glint render: frame " << frame << " (" << frame - first + 1 << "/"
                << last - first + 1 << ") " << frame_ms << " ms -> " << exr << "\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace
const Command kRenderCommand{&kSpec, run};
}  // namespace glint::cli
