// The dump schema's writer (see dump.h).
#include "glint/port/dump.h"

#include "glint/curvature/curvature_report.h"
#include "glint/image/write_image.h"
#include "glint/mesh/write_ply.h"

namespace glint::port {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

json rows(const glm::dmat4& m) {  // row-major: rows[r][c] = m[c][r]
  json out = json::array();
  for (int r = 0; r < 4; ++r) out.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return out;
}

json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

std::string as_relative(const fs::path& p) {
  return p.is_absolute() ? fs::proximate(p).generic_string() : p.generic_string();
}

const char* source_name(Source s) {
  switch (s) {
    case Source::kPort:
      return "port";
    case Source::kReference:
      return "reference";
  }
  return "";
}

void write_mesh(const fs::path& path, const render::PreparedScene& prepared) {
  std::vector<std::pair<std::string, std::vector<double>>> fields;
  if (prepared.highlights) {
    const curvature::CurvatureField& f = prepared.highlights->curvature;
    // A vector field as three scalar fields, PREFIXx, PREFIXy, PREFIXz.
    auto add_xyz = [&](const std::string& prefix, const std::vector<glm::dvec3>& v) {
      for (int k = 0; k < 3; ++k) {
        std::vector<double> component(v.size());
        for (size_t i = 0; i < v.size(); ++i) component[i] = v[i][k];
        fields.emplace_back(prefix + "xyz"[k], std::move(component));
      }
    };
    add_xyz("curvature_n", f.normal);
    fields.emplace_back("kappa_max", f.kappa_max);
    fields.emplace_back("kappa_min", f.kappa_min);
    add_xyz("emax_", f.e_max);
    add_xyz("emin_", f.e_min);
    fields.emplace_back("anisotropy_weight", f.anisotropy_weight);
  }
  mesh::write_ply(path, prepared.mesh, fields);
}

json light_json(const render::LightInputs& l, size_t index) {
  json j = {{"light", index},
            {"color", {l.world.color.r, l.world.color.g, l.world.color.b}},
            {"highlights", l.highlights}};
  j["kind"] = scene::format_name(l.world.kind);
  switch (l.world.kind) {
    case shading::LightKind::kDirectional:
      j["direction"] = vec3(l.object.direction);
      j["direction_world"] = vec3(l.world.direction);
      break;
    case shading::LightKind::kPoint:
      j["position"] = vec3(l.object.position);
      j["position_world"] = vec3(l.world.position);
      break;
  }
  return j;
}

}  // namespace

std::string dump_name(const std::string& file, bool range, int frame) {
  if (!range) return file;
  const auto dot = file.rfind('.');
  return frame_path({file.substr(0, dot) + "_", file.substr(dot), true, 4}, frame);  // _%04d
}

void claim_dump(OutputNames& outputs, const fs::path& dir, const FrameRange& frames) {
  std::vector<std::string> files = {"mesh.ply", "curvature.json", "port.json"};
  for (int f = frames.first; f <= frames.last; ++f)
    for (const char* file : {"image.exr", "highlight.exr", "projectors.json", "frame.json"})
      files.push_back(dump_name(file, frames.range, f));
  for (const std::string& file : files) outputs.claim(dir / file, "--dump's " + file);
}

void stage_scene_dump(OutputTransaction& outputs, const fs::path& dir,
                      const render::PreparedScene& prepared, const Provenance& provenance) {
  // A scene without highlights dumps what applies to it (mesh, frames), not an error.
  outputs.stage(dir / "mesh.ply", [&](const fs::path& temp) { write_mesh(temp, prepared); });
  json stages = {{"image.exr", source_name(provenance.image)}};
  if (prepared.highlights) {
    outputs.stage_text(dir / "curvature.json",
                       curvature::curvature_summary(prepared.highlights->curvature).dump(2) + "\n");
    stages["projectors.json"] = source_name(provenance.projectors);
    stages["curvature.json"] = source_name(provenance.curvature);
  }
  const json port = {{"version", 1},
                     {"program", provenance.program},
                     {"device", provenance.device},
                     {"stages", stages}};
  outputs.stage_text(dir / "port.json", port.dump(2) + "\n");
}

void stage_frame_dump(OutputTransaction& outputs, const fs::path& dir, const scene::Scene& scene,
                      const render::FrameInputs& inputs,
                      const std::vector<highlight::HighlightProjector>& projectors,
                      const image::Image& image, const image::Image* coverage, bool range) {
  const int f = inputs.frame;
  outputs.stage(dir / dump_name("image.exr", range, f),
                [&](const fs::path& temp) { image::write_exr(temp, image); });
  if (coverage)
    outputs.stage(dir / dump_name("highlight.exr", range, f),
                  [&](const fs::path& temp) { image::write_exr(temp, *coverage); });
  if (scene.highlights)
    outputs.stage_text(dir / dump_name("projectors.json", range, f),
                       highlight::projectors_to_json(projectors).dump(2) + "\n");
  outputs.stage_text(dir / dump_name("frame.json", range, f),
                     frame_json(scene, inputs).dump(2) + "\n");
}

json frame_json(const scene::Scene& scene, const render::FrameInputs& in) {
  const render::CameraMatrices& camera = in.camera;
  json eye = {{"orthographic", in.eye.orthographic}};
  if (in.eye.orthographic) {
    eye["direction"] = vec3(in.eye.direction);
    eye["direction_world"] = vec3(camera.view_point.to_eye);
  } else {
    eye["position"] = vec3(in.eye.position);
    eye["position_world"] = vec3(camera.view_point.eye);
  }
  json lights = json::array();
  for (size_t i = 0; i < in.lights.size(); ++i) lights.push_back(light_json(in.lights[i], i));
  json j = {{"version", 1},
            {"scene", as_relative(scene.path)},
            {"frame", in.frame},
            {"width", in.width},
            {"height", in.height},
            {"world_from_object", rows(in.world_from_object)},
            {"object_from_world", rows(in.object_from_world)},
            {"view_from_world", rows(camera.view_from_world)},
            {"clip_from_view", rows(camera.clip_from_view)},
            {"clip_from_world", rows(camera.clip_from_world)},
            {"eye", eye},
            {"lights", lights}};
  if (scene.highlights) {
    j["camera_right_object"] = vec3(in.camera_right);
    j["mesh_radius"] = in.mesh_radius;
  }
  return j;
}

}  // namespace glint::port
