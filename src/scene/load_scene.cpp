#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/scene/json_reader.h"
#include "glint/scene/scene.h"
#include "glint/scene/scene_schema.h"

namespace glint::scene {

namespace {

constexpr double kHuge = 1e12;

// The value the scene file names `name` (format_name, scene.h): every value of E is tried, so
// that a new one needs no edit here, only its name. E's underlying type holds 0..63.
template <typename E>
E from_name(const std::string& name) {
  for (int i = 0; i < 64; ++i)
    if (const char* n = format_name(E(i)); n != nullptr && name == n) return E(i);
  throw std::logic_error("scene: \"" + name + "\" names no value");  // choice() checked it
}

// A mesh "file" that starts with this names a file in the folder of the meshes the build
// extracted (CMakeLists.txt: GLINT_MESH_DIR), so that a scene in the source tree works with a
// build configured in any folder. The environment's GLINT_MESH_DIR, when set and not empty,
// overrides the build's folder (an installed glint, or meshes kept elsewhere).
constexpr std::string_view kMeshDirPrefix = "$GLINT_MESH_DIR/";

std::filesystem::path mesh_dir() {
  const char* env = std::getenv("GLINT_MESH_DIR");
  if (env != nullptr && env[0] != '\0') return env;
  return GLINT_DEFAULT_MESH_DIR;
}

glm::dvec3 unit(JsonReader& r, const std::string& key, const glm::dvec3& fallback) {
  const glm::dvec3 v = r.vec3(key, fallback);
  const double len = glm::length(v);
  if (!(len > 1e-12)) r.fail(key, "must be a non-zero vector");
  return v / len;
}

void read_image(JsonReader& r, ImageDesc& image) {
  image.width = r.integer("width", image.width, 1, 16384);
  image.height = r.integer("height", image.height, 1, 16384);
  image.samples = r.integer("samples", image.samples, 1, 8);
  image.background = r.color4("background", image.background);
}

void read_camera(JsonReader& r, CameraDesc& c) {
  c.projection = from_name<Projection>(r.choice("projection", "perspective"));
  c.position = r.vec3("position", c.position);
  c.target = r.vec3("target", c.target);
  c.up = unit(r, "up", c.up);
  c.fov_y_degrees = r.number("fov", c.fov_y_degrees, 1e-3, 179.0);
  c.ortho_height = r.number("height", c.ortho_height, 1e-9, kHuge);
  c.near = r.number("near", c.near, 1e-9, kHuge);
  c.far = r.number("far", c.far, 1e-9, kHuge);
  if (!(c.far > c.near)) r.fail("far", "must be greater than near");
  // Depth is z/w in float: past this ratio the depth buffer cannot tell surfaces apart and
  // the Z output's inversion, n f / (f - d (f - n)), divides by a rounded-away zero.
  if (!(c.far <= 1e9 * c.near)) r.fail("far", "far / near must be at most 1e9");
  const glm::dvec3 forward = c.target - c.position;
  if (!(glm::length(forward) > 1e-12)) r.fail("target", "must differ from position");
  if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-9)
    r.fail("up", "must not be parallel to the view direction");
}

glm::vec3 rgb(JsonReader& r, const std::string& key, const glm::vec3& fallback) {
  const glm::vec4 c = r.color4(key, glm::vec4(fallback, 1.0f));
  return glm::vec3(c);
}

void read_light(JsonReader& r, shading::Light& l) {
  l.kind = from_name<shading::LightKind>(r.choice("type", "directional"));
  if (l.kind == shading::LightKind::kDirectional) {
    l.direction = unit(r, "direction", l.direction);
  } else {
    l.position = r.vec3("position", l.position);
  }
  l.color = rgb(r, "color", l.color);
}

void read_material(JsonReader& r, shading::Material& m) {
  m.model = from_name<shading::ShadingModel>(r.choice("shading", "phong"));
  m.albedo = rgb(r, "albedo", m.albedo);
  m.k_a = float(r.number("ka", m.k_a, 0, kHuge));
  m.k_d = float(r.number("kd", m.k_d, 0, kHuge));
  m.k_s = float(r.number("ks", m.k_s, 0, kHuge));
  m.shininess = float(r.number("shininess", m.shininess, 0, 1e6));
  m.cartoon_specular = r.boolean("cartoon_specular", m.cartoon_specular);
  r.object("ramp", [&](JsonReader& ramp) {
    std::vector<double> t = ramp.numbers("thresholds", {}), l = ramp.numbers("levels", {});
    if (!ramp.has("thresholds") || !ramp.has("levels"))
      ramp.fail("levels", "a ramp needs both thresholds and levels");
    if (l.size() != t.size() + 1) ramp.fail("levels", "needs one more entry than thresholds");
    for (size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1])) ramp.fail("thresholds", "must be increasing");
    // Both are float: a finite number beyond float's range would become an infinity.
    for (const auto& [key, values] : {std::pair{"thresholds", &t}, std::pair{"levels", &l}})
      for (size_t i = 0; i < values->size(); ++i)
        if (!(std::abs((*values)[i]) <= double(std::numeric_limits<float>::max())))
          ramp.fail(key,
                    "entry " + std::to_string(i) + " lies beyond float's range (|x| <= 3.4e38)");
    m.ramp.thresholds.assign(t.begin(), t.end());
    m.ramp.levels.assign(l.begin(), l.end());
  });
}

void read_mesh(JsonReader& r, MeshSource& mesh, const std::filesystem::path& scene_path) {
  const bool has_file = r.has("file"), has_procedural = r.has("procedural");
  if (has_file == has_procedural)
    r.fail(has_file ? "procedural" : "file", "give exactly one of \"file\" and \"procedural\"");
  if (has_file) {
    const std::string name = r.string("file", "");
    if (name.starts_with(kMeshDirPrefix)) {
      mesh.file = mesh_dir() / name.substr(kMeshDirPrefix.size());
      return;
    }
    const std::filesystem::path file = name;
    mesh.file = file.is_absolute() ? file : scene_path.parent_path() / file;
    return;
  }
  const std::string kind = r.string("procedural", "");
  mesh::SurfaceKind parsed{};
  if (!mesh::parse_surface_kind(kind, &parsed)) {
    std::string list;
    for (const auto& v : value_names(*find_scene_key("/mesh/procedural")))
      list += (list.empty() ? "\"" : ", \"") + v + "\"";
    r.fail("procedural", "\"" + quote_for_message(kind) + "\" is not one of " + list);
  }
  // Each kind's own defaults (the knot: the paper's 2,880 faces).
  mesh::SurfaceParams p = mesh::default_surface_params(parsed);
  p.radius = r.number("radius", p.radius, 1e-12, kHuge);
  p.radii = r.vec3("radii", p.radii);
  p.major_radius = r.number("major_radius", p.major_radius, 1e-12, kHuge);
  p.minor_radius = r.number("minor_radius", p.minor_radius, 1e-12, kHuge);
  p.height = r.number("height", p.height, 1e-12, kHuge);
  p.size = r.number("size", p.size, 1e-12, kHuge);
  p.saddle_scale = r.number("saddle_scale", p.saddle_scale, -kHuge, kHuge);
  p.knot_p = r.integer("p", p.knot_p, 1, 64);
  p.knot_q = r.integer("q", p.knot_q, 1, 64);
  p.tube_radius = r.number("tube_radius", p.tube_radius, 1e-12, kHuge);
  p.resolution_u = r.integer("resolution_u", p.resolution_u, 1, 1 << 16);
  p.resolution_v = r.integer("resolution_v", p.resolution_v, 1, 1 << 16);
  p.subdivisions = r.integer("subdivisions", p.subdivisions, 0, 10);
  mesh.procedural = p;
}

void read_transform(JsonReader& r, ObjectTransform& t) {
  t.translate = r.vec3("translate", t.translate);
  t.scale = r.number("scale", t.scale, 1e-12, kHuge);
  r.object("rotate", [&](JsonReader& rot) {
    t.rotate_axis = unit(rot, "axis", t.rotate_axis);
    t.rotate_degrees = rot.number("degrees", 0, -kHuge, kHuge);
  });
}

void read_animation(JsonReader& r, Animation& a) {
  a.axis = unit(r, "axis", a.axis);
  a.degrees_per_frame = r.number("degrees_per_frame", a.degrees_per_frame, -kHuge, kHuge);
  a.frames = r.integer("frames", a.frames, 1, 1000000);
}

void read_projector_params(JsonReader& r, highlight::ProjectorParams& p) {
  p.threshold = r.number("threshold", p.threshold, 0.0, 0.999999);
  if (!r.is_string("radius_bound"))
    p.radius_bound = r.number("radius_bound", p.radius_bound, 1e-12, kHuge);
  p.up = r.choice("up", p.up == highlight::UpAxis::kEMin ? "e_min" : "e_max") == "e_min"
             ? highlight::UpAxis::kEMin
             : highlight::UpAxis::kEMax;
  p.rotation = r.number("rotate", p.rotation * 180.0 / M_PI, -kHuge, kHuge) * M_PI / 180.0;
  if (r.has("translate")) {
    const auto t = r.numbers("translate", {});
    if (t.size() != 2) r.fail("translate", "expected [right, up] in half-sizes");
    p.translate_right = t[0];
    p.translate_up = t[1];
  }
  if (r.has("scale")) {
    const std::vector<double> k = r.numbers("scale", {});
    if (k.size() != 2) r.fail("scale", "expected [scale_max, scale_min]");
    if (!(k[0] > 0 && k[1] > 0)) r.fail("scale", "curvature scale factors must be > 0");
    p.scale_max = k[0];
    p.scale_min = k[1];
  }
  p.depth_scale = r.number("depth_scale", p.depth_scale, 1e-6, kHuge);
  highlight::validate_projector_params(p, r.file(), r.pointer());
}

void read_highlights(JsonReader& r, HighlightDesc& h, const std::filesystem::path& scene_path) {
  using highlight::SpecularSolve;
  const std::string texture = r.string("texture", "circle");
  if (texture == "circle") {
    h.texture.kind = HighlightTextureDesc::Kind::kCircle;
  } else if (texture == "exclamation") {
    h.texture.kind = HighlightTextureDesc::Kind::kExclamation;
  } else {
    h.texture.kind = HighlightTextureDesc::Kind::kFile;
    const std::filesystem::path file = texture;
    h.texture.file = file.is_absolute() ? file : scene_path.parent_path() / file;
  }
  h.texture.size = r.integer("texture_size", h.texture.size, 8, 4096);
  h.color = rgb(r, "color", h.color);
  h.intensity = float(r.number("intensity", h.intensity, 0, kHuge));
  h.blend = from_name<raster::BlendMode>(r.choice("blend", "over"));
  if (r.is_string("radius_bound")) {
    h.radius_bound = r.choice("radius_bound", "mesh") == "mesh" ? HighlightDesc::RadiusBound::kMesh
                                                                : HighlightDesc::RadiusBound::kBall;
  } else if (r.has("radius_bound")) {
    h.radius_bound = HighlightDesc::RadiusBound::kGiven;
  }
  read_projector_params(r, h.settings.projector);
  auto& pts = h.settings.points;
  pts.solve =
      r.choice("solve", "linear") == "linear" ? SpecularSolve::kLinear : SpecularSolve::kExact;
  pts.barycentric_eps = r.number("barycentric_eps", pts.barycentric_eps, 0, 1);
  pts.max_relative_residual = r.number("max_relative_residual", pts.max_relative_residual, 0, 1);
  pts.merge_tolerance = r.number("merge_tolerance", pts.merge_tolerance, 0, kHuge);
  pts.ridges = r.boolean("ridges", pts.ridges);
  pts.newton_iterations = r.integer("newton_iterations", pts.newton_iterations, 0, 100);
  highlight::validate_specular_point_options(pts, r.file(), r.pointer());
  h.one_per_region = r.boolean("one_per_region", h.one_per_region);
  auto& rest = h.settings.restriction;
  rest.facing_threshold = r.number("facing_threshold", rest.facing_threshold, -0.999999, 0.999999);
  rest.box_test = r.choice("box_test", "sat") == "sat" ? highlight::BoxTest::kSeparatingAxis
                                                       : highlight::BoxTest::kBoundingBox;
  r.object("curvature", [&](JsonReader& c) {
    auto& o = h.curvature;
    o.radius = c.number("radius", o.radius, 0, kHuge);
    o.default_radius_factor = c.number("radius_factor", o.default_radius_factor, 1e-3, 1e3);
    // "ball": "paper" | "exact" names the ball (docs/error-vs-time.md chose the default);
    // "exact": true/false is the older spelling of the same choice. Both given must agree.
    const bool has_ball = c.has("ball"), has_exact = c.has("exact");
    o.exact_ball = c.boolean("exact", o.exact_ball);
    if (has_ball) {
      const bool exact = c.choice("ball", o.exact_ball ? "exact" : "paper") == "exact";
      if (has_exact && exact != o.exact_ball)
        c.fail("ball", "contradicts \"exact\": " + std::string(o.exact_ball ? "true" : "false"));
      o.exact_ball = exact;
    }
    o.unsigned_dihedral = c.boolean("unsigned", o.unsigned_dihedral);
    h.fallback_reference_given = c.has("fallback_reference");
    if (h.fallback_reference_given) o.fallback_reference = unit(c, "fallback_reference", {0, 1, 0});
  });
}

}  // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& name,
                  const JsonLimits& limits) {
  // One reader, one set of rules for every JSON input (core/json_file.h): NUL bytes, depth,
  // duplicate keys (a scene that says a thing twice is ambiguous), numbers beyond double.
  const nlohmann::json root = parse_json(text, name.string(), limits);
  Scene scene;
  scene.path = name;
  std::vector<std::string> light_highlight;  // JSON pointer of lights/i when it has "highlight"
  JsonReader r(root, name.string(), "");
  r.string("comment", "");  // free text, ignored
  r.object("image", [&](JsonReader& c) { read_image(c, scene.image); });
  r.object("camera", [&](JsonReader& c) { read_camera(c, scene.camera); });
  if (r.has("lights")) {
    r.array_of_objects("lights", [&](JsonReader& c, size_t) {
      shading::Light l;
      read_light(c, l);
      scene.lights.push_back(l);
      // Read after the scene-wide section below; keep the raw objects' places for now.
      light_highlight.push_back(c.has("highlight") ? c.pointer() : std::string());
    });
    if (scene.lights.empty()) r.fail("lights", "an empty list: give at least one light");
  } else {
    scene.lights.push_back(shading::Light{});
  }
  r.object("material", [&](JsonReader& c) { read_material(c, scene.material); });
  if (!r.has("mesh")) throw InputError(name.string(), "/mesh", "missing: a scene needs a mesh");
  r.object("mesh", [&](JsonReader& c) { read_mesh(c, scene.mesh, name); });
  r.object("transform", [&](JsonReader& c) { read_transform(c, scene.transform); });
  r.object("animation", [&](JsonReader& c) { read_animation(c, scene.animation); });
  if (r.has("highlights")) {
    HighlightDesc h;
    r.object("highlights", [&](JsonReader& c) { read_highlights(c, h, name); });
    h.light_projector.assign(scene.lights.size(), std::nullopt);
    h.light_enabled.assign(scene.lights.size(), true);
    h.light_radius_bound.assign(scene.lights.size(), false);
    scene.highlights = h;
  }
  // Per-light overrides start from the scene-wide projector parameters.
  for (size_t i = 0; i < light_highlight.size(); ++i) {
    if (light_highlight[i].empty()) continue;
    const nlohmann::json& object = root.at("lights").at(i).at("highlight");
    if (!scene.highlights)
      throw InputError(name.string(), light_highlight[i] + "/highlight",
                       "a light's highlight needs the scene's \"highlights\" section");
    JsonReader c(object, name.string(), light_highlight[i] + "/highlight");
    highlight::ProjectorParams p = scene.highlights->settings.projector;
    read_projector_params(c, p);
    scene.highlights->light_radius_bound[i] = c.has("radius_bound");
    scene.highlights->light_enabled[i] = c.boolean("enabled", true);
    c.finish();
    scene.highlights->light_projector[i] = p;
  }
  r.finish();
  return scene;
}

Scene load_scene(const std::filesystem::path& path, const JsonLimits& limits) {
  // A scene is a small text; the cap bounds what a wrong file (a mesh, an image) can cost.
  return parse_scene(read_regular_file(path, limits.max_bytes), path, limits);
}

const char* format_name(Projection p) {
  switch (p) {
    case Projection::kPerspective:
      return "perspective";
    case Projection::kOrthographic:
      return "orthographic";
  }
  return nullptr;
}

const char* format_name(shading::LightKind k) {
  switch (k) {
    case shading::LightKind::kDirectional:
      return "directional";
    case shading::LightKind::kPoint:
      return "point";
  }
  return nullptr;
}

const char* format_name(shading::ShadingModel m) {
  switch (m) {
    case shading::ShadingModel::kPhong:
      return "phong";
    case shading::ShadingModel::kGouraud:
      return "gouraud";
    case shading::ShadingModel::kCartoon:
      return "cartoon";
  }
  return nullptr;
}

const char* format_name(raster::BlendMode b) {
  switch (b) {
    case raster::BlendMode::kPremultipliedOver:
      return "over";
    case raster::BlendMode::kAdd:
      return "add";
    case raster::BlendMode::kReplace:  // the base pass's, not a highlight's
      return nullptr;
  }
  return nullptr;
}

std::vector<std::pair<std::filesystem::path, std::string>> input_files(const Scene& scene) {
  std::vector<std::pair<std::filesystem::path, std::string>> inputs = {{scene.path, "the scene"}};
  if (!scene.mesh.file.empty()) inputs.push_back({scene.mesh.file, "the mesh"});
  if (scene.highlights && !scene.highlights->texture.file.empty())
    inputs.push_back({scene.highlights->texture.file, "the highlight texture"});
  return inputs;
}

}  // namespace glint::scene
