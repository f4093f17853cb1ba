// glint/render/camera.h -- camera and object matrices for one frame.
//
// Conventions
//  - view space: right-handed, camera at the origin looking down -z, y up (glm::lookAtRH).
//  - clip space: Direct3D/Vulkan depth, z/w in [0, 1] from near to far (glm::*RH_ZO); the
//    raster stage maps NDC y = +1 to the top row, so images are upright.
//  - Perspective: vertical field of view, aspect = width / height. Orthographic: view volume
//    ortho_height tall, ortho_height * aspect wide.
//  - All matrices in double; the vertex stage converts its results to float.
#pragma once

#include <glm/mat4x4.hpp>

#include "glint/scene/scene.h"
#include "glint/shading/material.h"

namespace glint::render {

struct CameraMatrices {
  glm::dmat4 view_from_world{1.0};
  glm::dmat4 clip_from_view{1.0};
  glm::dmat4 clip_from_world{1.0};
  shading::ViewPoint view_point;  // for shading: eye position or direction to the eye, world space
};

CameraMatrices camera_matrices(const scene::CameraDesc& camera, int width, int height);

// The camera's right in world space, unit: normalize((target - position) x up).
glm::dvec3 camera_right(const scene::CameraDesc& camera);

// T * R(animation, frame) * R(rotate) * S (scene.h).
glm::dmat4 world_from_object(const scene::ObjectTransform& transform,
                             const scene::Animation& animation, int frame);

}  // namespace glint::render
