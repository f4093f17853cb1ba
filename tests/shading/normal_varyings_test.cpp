// The base pass's normal-only varyings (SurfaceVaryings::kNormal, BaseShading's pair for a
// Phong material that never reads the world position): the same image, bit for bit, as the
// position-and-normal pair, through the whole rasterizer, with either instruction set.
#include <doctest/doctest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "glint/core/parallel.h"
#include "glint/mesh/procedural.h"
#include "glint/raster/renderer.h"
#include "glint/shading/surface_shaders.h"

using namespace glint;
using namespace glint::shading;

namespace {

raster::Framebuffer draw(const mesh::TriangleMesh& mesh, const raster::VertexShader& vs,
                         const raster::PixelShader& ps, int width, int height, VectorIsa isa,
                         ThreadPool& pool) {
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = mesh.vertex_count();
  call.triangles = mesh.triangles.data();
  call.triangle_count = mesh.triangle_count();
  raster::Framebuffer target(width, height, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f), 1.0f);
  raster::Renderer renderer(pool);
  renderer.set_isa(isa);
  renderer.draw(call, target);
  return target;
}

}  // namespace

TEST_CASE("base pass: the normal-only varyings give the position-and-normal pair's image") {
  mesh::SurfaceParams params;
  params.kind = mesh::SurfaceKind::kSphereUV;
  params.resolution_u = 48, params.resolution_v = 24;
  const mesh::TriangleMesh mesh = mesh::make_procedural(params).mesh;
  SurfaceUniforms uni;
  uni.world_from_object = glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -0.05, 0.0)) *
                          glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 0.8, 1.1));
  uni.view.eye = glm::dvec3(0.3, 0.4, 3.5);
  const glm::dmat4 view = glm::lookAt(uni.view.eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0));
  uni.material.albedo = glm::vec3(0.8f, 0.3f, 0.2f);
  uni.material.k_a = 0.1f, uni.material.k_d = 0.7f, uni.material.k_s = 0.0f;
  uni.lights = {ShaderLight{false, glm::normalize(glm::vec3(1, 1, 1)), glm::vec3(1)},
                ShaderLight{false, glm::normalize(glm::vec3(-1, 0.2f, 0.5f)), glm::vec3(0.4f)}};
  std::vector<VectorIsa> isas = {VectorIsa::kBaseline};
  if (best_vector_isa() == VectorIsa::kAvx2)
    isas.push_back(VectorIsa::kAvx2);
  else
    MESSAGE("this CPU has no AVX2: only the baseline path is checked");
  ThreadPool pool(2);
  int compared = 0, lit = 0;
  for (VectorIsa isa : isas)
    for (const glm::ivec2 size : {glm::ivec2(97, 61), glm::ivec2(160, 130)}) {
      // A projection whose near plane cuts the sphere for one size: clipped triangles too.
      const double near = size.x == 97 ? 3.0 : 0.5;
      uni.clip_from_world = glm::perspectiveRH_ZO(0.7, double(size.x) / size.y, near, 10.0) * view;
      uni.isa = isa;
      const BaseShading base(mesh, uni);
      REQUIRE(base.vertex_shader().varyings().count == 3);  // the normal alone
      const SurfaceVertexShader full_vs(mesh, uni);
      const PhongPixelShader full_ps(uni);
      REQUIRE(full_vs.varyings().count == 6);
      const raster::Framebuffer a =
          draw(mesh, base.vertex_shader(), base.pixel_shader(), size.x, size.y, isa, pool);
      const raster::Framebuffer b = draw(mesh, full_vs, full_ps, size.x, size.y, isa, pool);
      INFO("isa " << int(isa) << ", " << size.x << " x " << size.y);
      CHECK(std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0);
      CHECK(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0);
      for (const glm::vec4& c : b.color) lit += c.r > 0.5f;
      ++compared;
    }
  CHECK(compared == 2 * int(isas.size()));
  CHECK(lit > 1000);  // the sphere was drawn, and lit

  // Where blinn_phong reads the position (a point light; a specular term in a perspective
  // view) the base pass keeps the six varyings, and PhongPixelShader refuses kNormal.
  SurfaceUniforms point = uni;
  point.lights.push_back(ShaderLight{true, glm::vec3(2, 3, 4), glm::vec3(1)});
  CHECK(phong_reads_position(point));
  CHECK(BaseShading(mesh, point).vertex_shader().varyings().count == 6);
  CHECK_THROWS_AS(PhongPixelShader(point, SurfaceVaryings::kNormal), std::invalid_argument);
  SurfaceUniforms specular = uni;
  specular.material.k_s = 0.5f;
  CHECK(phong_reads_position(specular));
  specular.view.orthographic = true;
  CHECK(!phong_reads_position(specular));
  CHECK(!phong_reads_position(uni));
}
