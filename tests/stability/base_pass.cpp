// Compiled twice (tests/CMakeLists.txt): plain into test_stability, and with
// GLINT_BASE_PASS_DOUBLE next to the double build of src/shading/phong_pixel_shader.cpp, where
// PhongPixelShader names the double variant (glint::shading::base_pass_double::PhongPixelShader).
#include "base_pass.h"

#include "glint/raster/renderer.h"
#include "glint/render/camera.h"
#include "glint/shading/surface_shaders.h"

#if defined(GLINT_BASE_PASS_DOUBLE)
#define GLINT_BASE_PASS_FUNCTION base_pass_double
#else
#define GLINT_BASE_PASS_FUNCTION base_pass_float
#endif

namespace glint::stability {

raster::Framebuffer GLINT_BASE_PASS_FUNCTION(const scene::Scene& scene,
                                             const render::PreparedScene& prepared,
                                             ThreadPool& pool) {
  const int width = scene.image.width, height = scene.image.height;
  const render::CameraMatrices camera = render::camera_matrices(scene.camera, width, height);
  shading::SurfaceUniforms uniforms;
  uniforms.world_from_object = render::world_from_object(scene.transform, scene.animation, 0);
  uniforms.clip_from_world = camera.clip_from_world;
  uniforms.material = scene.material;
  uniforms.lights = shading::to_shader_lights(scene.lights);
  uniforms.view = camera.view_point;
  shading::SurfaceVertexShader vs(prepared.mesh, uniforms);
  shading::PhongPixelShader ps(uniforms);
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = prepared.mesh.vertex_count();
  call.triangles = prepared.mesh.triangles.data();
  call.triangle_count = prepared.mesh.triangle_count();
  raster::Framebuffer target(width, height, scene.image.background, 1.0f);
  raster::Renderer renderer(pool);
  renderer.draw(call, target);
  return target;
}

}  // namespace glint::stability
