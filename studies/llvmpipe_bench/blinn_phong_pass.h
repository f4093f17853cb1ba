// llvmpipe_bench/blinn_phong_pass.h -- one mesh drawn with per-pixel Blinn-Phong into an FBO.
//
// The reference workload glint's frame time is compared against, in plain OpenGL 3.3 core:
//  - Framebuffer: width x height, colour GL_RGBA32F, depth GL_DEPTH_COMPONENT32F, cleared to
//    colour (0, 0, 0, 0) and depth 1 every frame.
//  - Geometry: ports/gl's MeshBuffers (one interleaved buffer of float positions and normals,
//    object space, converted from the mesh's doubles; one of uint32 indices); uploaded once.
//  - Vertex stage: p_world = world_from_object * p_object, normal_world = inverse-transpose
//    of world_from_object's 3x3 times the normal; clip = perspective(fov_y, width/height, near,
//    far) * lookAt(eye, target, up), OpenGL's conventions (right-handed world, NDC z in
//    [-1, 1]). Matrices are formed in double and handed to GL as float.
//  - Fixed function: depth test GL_LESS, back faces culled, counter-clockwise is front (the
//    mesh module's winding seen from outside).
//  - Shaders: GLSL 4.50 core (ports/gl's program helper), else plain 3.3 core code.
//  - Pixel stage, per pixel with the interpolated world position p and normal, glint's
//    Blinn-Phong exactly as glint/shading/material.h defines it:
//      N = normalize(normal), L = to_light (unit), V = normalize(eye - p), H = normalize(L + V)
//      colour = k_a*albedo + radiance*(k_d*albedo*max(N.L, 0)
//                                      + k_s*max(N.H, 0)^shininess * [N.L > 0])
//    written unclamped with alpha 1. The clear leaves alpha 0, which is how coverage is
//    counted; the clear colour costs the same whatever it is.
// Not done here: timing, synchronisation (draw() only submits; the caller calls glFinish),
// context creation (a current context, gl, must exist for the object's whole life).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <GL/glcorearb.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/egl_context.h"
#include "gl/gl_object.h"
#include "gl/mesh_buffers.h"
#include "glint/mesh/triangle_mesh.h"

namespace llvmpipe_bench {

struct Camera {
  glm::dvec3 eye{0, 0, 4}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y_degrees = 45, near = 0.1, far = 100;
};

struct DirectionalLight {
  glm::dvec3 to_light{1, 1,
                      1};  // world space, from the surface towards the light; normalised on use
  glm::dvec3 radiance{1, 1, 1};
};

struct BlinnPhongMaterial {
  glm::dvec3 albedo{0.8, 0.3, 0.2};
  double k_a = 0.1, k_d = 0.7, k_s = 0.5, shininess = 40;
};

class BlinnPhongPass {
 public:
  // mesh: #V positions and #V unit normals (object space), #F CCW triangles. Throws
  // std::runtime_error when a GL object cannot be made (shader compile log included).
  BlinnPhongPass(glint_gl::EglContext& gl, const glint::mesh::TriangleMesh& mesh, int width,
                 int height);
  ~BlinnPhongPass();
  BlinnPhongPass(const BlinnPhongPass&) = delete;
  BlinnPhongPass& operator=(const BlinnPhongPass&) = delete;

  // Sets the uniforms for every later draw(). world_from_object: rigid motion times uniform
  // scale (glint's scene transform), identity for the benchmark objects.
  void set_scene(const glm::dmat4& world_from_object, const Camera& camera,
                 const DirectionalLight& light, const BlinnPhongMaterial& material);

  // Clears and draws the mesh once; returns without waiting for the GPU (llvmpipe) to finish.
  void draw();

  // height x width x 4 floats (RGBA), row 0 = top of the image (flipped from GL's bottom-up).
  // Waits for all drawing (glReadPixels is synchronous).
  std::vector<float> read_rgba() const;

 private:
  int width_ = 0, height_ = 0;
  std::unique_ptr<glint_gl::MeshBuffers> mesh_;  // ports/gl's: the port's upload
  glint_gl::GlProgram program_;
  GLuint uniforms_ = 0;  // port::FrameUniforms, binding 0
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace llvmpipe_bench
