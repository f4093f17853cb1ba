// glint/scene/scene.h -- a scene as plain data, read from JSON (docs/scene-format.md).
//
// Conventions
//  - World space: right-handed, y up, scene units. Angles in the file are degrees.
//  - The object is placed by world_from_object = T(translate) * R(animation, frame) *
//    R(rotate) * S(scale): uniform scale, then the static rotation, then the animation's
//    rotation about its axis through the object-space origin, then the translation. Rigid
//    plus uniform scale only, so curvature computed once in object space stays valid (it
//    scales by 1/scale).
//  - A scene names only what it uses: no highlights section, no curvature, no highlight pass.
// The scene module only reads and validates; it loads no mesh and renders nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glint/core/json_file.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/highlight/projector_set.h"
#include "glint/mesh/procedural.h"
#include "glint/raster/pipeline.h"
#include "glint/shading/material.h"

namespace glint::scene {

enum class Projection { kPerspective, kOrthographic };

struct CameraDesc {
  Projection projection = Projection::kPerspective;
  glm::dvec3 position = glm::dvec3(0, 0, 4);
  glm::dvec3 target = glm::dvec3(0);
  glm::dvec3 up = glm::dvec3(0, 1, 0);
  double fov_y_degrees = 45.0;  // perspective: vertical field of view
  double ortho_height = 3.0;    // orthographic: height of the view volume, world units
  double near = 0.1, far = 100.0;
};

struct MeshSource {
  std::filesystem::path file;  // resolved against the scene file's folder; empty if procedural
  std::optional<mesh::SurfaceParams> procedural;
};

struct ObjectTransform {
  glm::dvec3 translate = glm::dvec3(0);
  glm::dvec3 rotate_axis = glm::dvec3(0, 1, 0);
  double rotate_degrees = 0;
  double scale = 1;
};

struct Animation {
  glm::dvec3 axis = glm::dvec3(0, 1, 0);
  double degrees_per_frame = 0;
  int frames = 1;  // frames 0 .. frames-1 make the whole animation
};

struct ImageDesc {
  int width = 512, height = 512;
  int samples = 1;  // ordered N x N supersampling per pixel, box resolve; 1 = off
  glm::vec4 background = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // linear RGBA
};

// The stylized highlights (docs/method.md §2-§8). Present only when the scene has a "highlights"
// section; without it no curvature, no specular points and no highlight pass run.
struct HighlightTextureDesc {
  enum class Kind { kCircle, kExclamation, kFile } kind = Kind::kCircle;
  std::filesystem::path file;  // kFile: resolved against the scene's folder
  int size = 256;              // built-in shapes: texels per side
};

struct HighlightDesc {
  highlight::HighlightSettings settings;  // for every light unless overridden
  // Per light (same order as Scene::lights): projector parameters replacing settings.projector
  // for that light; empty optional = the shared ones. `enabled` false skips that light.
  std::vector<std::optional<highlight::ProjectorParams>> light_projector;
  std::vector<bool> light_enabled;
  // Per light: it gave a radius bound of its own (a number), which stands whatever
  // radius_bound the scene chose below.
  std::vector<bool> light_radius_bound;
  // The bound r of rho = min(1/|kappa|, r) (docs/method.md §4). kMesh (default): the mesh's
  // bounding-sphere radius, object space. **Deviation:** the paper bounds by the radius of
  // the curvature ball B, a few edge lengths, which caps nearly every highlight at that size
  // whatever the curvature (a unit sphere's s_t = 0.9 highlight would shrink from 0.44 to
  // about 0.09); kBall keeps the paper's choice selectable; kGiven: the number in the scene.
  enum class RadiusBound { kMesh, kBall, kGiven } radius_bound = RadiusBound::kMesh;
  HighlightTextureDesc texture;
  glm::vec3 color = glm::vec3(1.0f);  // tint of the (white) highlight texture, linear RGB
  float intensity = 1.0f;
  raster::BlendMode blend = raster::BlendMode::kPremultipliedOver;
  curvature::CurvatureOptions curvature;
  bool fallback_reference_given = false;  // else the camera's right, in object space (frame 0)
  // Keep one projector per highlight region: projectors of one light whose kept triangles
  // overlap paint the same region; only the one nearest a perfect maximum (largest N.H,
  // then lowest seed triangle) is kept. A per-frame rule, so it holds across a split or
  // merge without state between frames (docs/method.md §9 leaves tracking open).
  bool one_per_region = false;
};

struct Scene {
  std::filesystem::path path;  // the file it came from
  ImageDesc image;
  CameraDesc camera;
  std::vector<shading::Light> lights;  // default: one directional light from (1, 1, 1)
  shading::Material material;
  MeshSource mesh;
  ObjectTransform transform;
  Animation animation;
  std::optional<HighlightDesc> highlights;
};

// The scene file's name of each value of the closed sets it names (docs/scene-format.md),
// null for a value it does not name (BlendMode::kReplace). One exhaustive switch each: a new
// value is a compile error there until the format names it, and the reader then reads it.
const char* format_name(Projection projection);
const char* format_name(shading::LightKind kind);
const char* format_name(shading::ShadingModel model);
const char* format_name(raster::BlendMode blend);

// The files a scene reads besides itself (its mesh, its highlight texture), each with what it
// is ("the mesh"), the scene first: what no output of a run may overwrite.
std::vector<std::pair<std::filesystem::path, std::string>> input_files(const Scene& scene);

// The limits a scene file is read under (core/json_file.h): 64 MiB of text, depth 64; a
// command sets max_memory from its budget.
inline JsonLimits scene_json_limits() {
  JsonLimits limits;
  limits.max_bytes = kSceneJsonBytes;
  return limits;
}

// Reads and validates a scene file. Throws InputError naming the file and JSON pointer
// (MemoryBudgetError when its document alone would pass limits.max_memory).
Scene load_scene(const std::filesystem::path& path, const JsonLimits& limits = scene_json_limits());
// The same from text (tests); `name` stands for the file in messages and resolves paths.
Scene parse_scene(const std::string& text, const std::filesystem::path& name,
                  const JsonLimits& limits = scene_json_limits());

}  // namespace glint::scene
