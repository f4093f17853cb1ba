// llvmpipe_bench/workload_scene.cpp -- a glint scene file as a Workload (see workload.h).
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/core/error.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"
#include "glint/scene/scene.h"
#include "llvmpipe_bench/workload.h"

namespace llvmpipe_bench {

Workload workload_from_scene(const std::filesystem::path& scene_file) {
  const glint::scene::Scene scene = glint::scene::load_scene(scene_file);
  const std::string file = scene_file.string();
  const auto unsupported = [&](const std::string& place, const std::string& what) {
    throw glint::InputError(file, place,
                            what +
                                " (llvmpipe_bench times one directional "
                                "light, per-pixel Blinn-Phong, 1 sample)");
  };
  if (scene.camera.projection != glint::scene::Projection::kPerspective)
    unsupported("/camera/projection", "orthographic camera");
  if (scene.lights.size() != 1 || scene.lights[0].kind != glint::shading::LightKind::kDirectional)
    unsupported("/lights", "not exactly one directional light");
  if (scene.material.model != glint::shading::ShadingModel::kPhong)
    unsupported("/material/shading", "not phong");
  if (scene.image.samples != 1) unsupported("/image/samples", "supersampling");

  Workload w;
  w.mesh = scene.mesh.procedural ? glint::mesh::make_procedural(*scene.mesh.procedural).mesh
                                 : glint::mesh::load_mesh(scene.mesh.file);
  // world_from_object = T(translate) * R(animation, frame 0 = identity) * R(rotate) * S(scale)
  // (glint/scene/scene.h).
  const glint::scene::ObjectTransform& t = scene.transform;
  w.world_from_object =
      glm::translate(glm::dmat4(1.0), t.translate) *
      glm::rotate(glm::dmat4(1.0), glm::radians(t.rotate_degrees), t.rotate_axis) *
      glm::scale(glm::dmat4(1.0), glm::dvec3(t.scale));
  w.camera.eye = scene.camera.position;
  w.camera.target = scene.camera.target;
  w.camera.up = scene.camera.up;
  w.camera.fov_y_degrees = scene.camera.fov_y_degrees;
  w.camera.near = scene.camera.near;
  w.camera.far = scene.camera.far;
  w.light.to_light = scene.lights[0].direction;
  w.light.radiance = glm::dvec3(scene.lights[0].color);
  w.material.albedo = glm::dvec3(scene.material.albedo);
  w.material.k_a = scene.material.k_a;
  w.material.k_d = scene.material.k_d;
  w.material.k_s = scene.material.k_s;
  w.material.shininess = scene.material.shininess;
  w.width = scene.image.width;
  w.height = scene.image.height;
  return w;
}

}  // namespace llvmpipe_bench
