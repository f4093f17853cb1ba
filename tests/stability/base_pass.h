// tests/stability/base_pass.h -- the base pass of a scene, drawn alone (no highlight pass),
// with the reference's float PhongPixelShader or with its double variant
// (GLINT_BASE_PASS_DOUBLE, surface_shaders.h). base_pass.cpp is compiled twice, once per
// variant, so both functions are the same code around a different shader.
#pragma once

#include "glint/core/parallel.h"
#include "glint/raster/pipeline.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::stability {

// Frame 0 of `scene` at its own size and one sample per pixel: the camera, the object's
// placement, the lights and the material as render_frame sets them up, Phong shading.
raster::Framebuffer base_pass_float(const scene::Scene& scene,
                                    const render::PreparedScene& prepared, ThreadPool& pool);
raster::Framebuffer base_pass_double(const scene::Scene& scene,
                                     const render::PreparedScene& prepared, ThreadPool& pool);

}  // namespace glint::stability
