// llvmpipe_bench/workload.h -- everything one timed frame draws: mesh, placement, camera,
// light, material, image size.
//
// It comes either from the command line (built-in benchmark meshes, explicit camera) or from
// a glint scene file, read by glint's own scene module (glint_scene's load_scene), so that
// llvmpipe and `glint bench SCENE` draw the same thing by construction. Only what both
// renderers can time alike is accepted from a scene: a perspective camera, exactly one
// directional light, Phong (per-pixel Blinn-Phong) shading, no supersampling; anything else
// throws glint::InputError naming the scene file.
#pragma once

#include <filesystem>

#include <glm/mat4x4.hpp>

#include "glint/mesh/triangle_mesh.h"
#include "llvmpipe_bench/blinn_phong_pass.h"

namespace llvmpipe_bench {

struct Workload {
  glint::mesh::TriangleMesh mesh;     // object space
  glm::dmat4 world_from_object{1.0};  // scene transform at animation frame 0
  Camera camera;
  DirectionalLight light;
  BlinnPhongMaterial material;
  int width = 1024, height = 1024;
};

// Reads scene_file with glint::scene::load_scene, loads or generates its mesh. Throws InputError.
Workload workload_from_scene(const std::filesystem::path& scene_file);

}  // namespace llvmpipe_bench
