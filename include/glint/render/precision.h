// glint/render/precision.h -- whether float world positions can hold a scene's object.
//
// The set-up is double, but the vertex stage hands world positions on as float
// (shading/surface_shaders.h), as a GPU would: a coordinate of magnitude M is known only to
// float's spacing there, about M * 2^-23. Far from the origin an object of size S keeps only
// S / spacing steps across it, and the shading (V, L of point lights) follows those steps:
// at 1e7 with S = 1 the spacing is 1 and the image is garbage. Rather than draw it, a scene
// whose spacing exceeds kMaxRelativeSpacing of the object's size is refused with a message.
//
// Conventions
//  - World space, scene units. size = transform scale * the mesh's bounding-sphere radius
//    about its bounding box's centre; reach = |translate|_inf + scale * max |p| (object
//    space), a bound on every world coordinate the object takes in any frame (the animation
//    turns about the object's origin, scene.h), so the test is per scene, not per frame.
//  - spacing = the distance from float(reach) to the next float up.
// Measured (docs/stability.md, "Scale and position"): translated by 1e4 a unit sphere's
// spacing is 9.8e-4 of its size and its image within 2e-4 of the untranslated one.
#pragma once

#include "glint/mesh/triangle_mesh.h"
#include "glint/scene/scene.h"

namespace glint::render {

inline constexpr double kMaxRelativeSpacing = 1e-3;

struct FloatPrecision {
  double reach = 0;     // largest |world coordinate| the object can take
  double size = 0;      // the object's bounding-sphere radius in world units
  double spacing = 0;   // float's spacing at `reach`
  double relative = 0;  // spacing / size (0 for an object of size 0)
};

FloatPrecision float_precision(const scene::Scene& scene, const mesh::TriangleMesh& mesh);

// Throws InputError(scene path, "/transform/translate", ...) when the relative spacing
// exceeds kMaxRelativeSpacing, naming the reach, the spacing, the size and the limit.
void check_float_precision(const scene::Scene& scene, const mesh::TriangleMesh& mesh);

}  // namespace glint::render
