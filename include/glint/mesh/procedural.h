// glint/mesh/procedural.h -- analytic surfaces, tessellated, with their exact differential
// geometry at every vertex (the ground truth for the curvature and highlight tests).
//
// Conventions
//  - Object space, right-handed, y up for surfaces of revolution (their axis is y) unless
//    noted; lengths in scene units; curvature in 1/length.
//  - Normals outward; a convex surface has positive curvature (kappa > 0 on a sphere).
//  - kappa_max >= kappa_min. e_max is the direction of the curvature kappa_max and e_min of
//    kappa_min, unit tangent vectors; (e_max, e_min, normal) right-handed. At umbilic points
//    (sphere, plane, ellipsoid/torus where it happens) `umbilic` is true and the directions
//    are an arbitrary orthonormal tangent pair.
//  - Triangles counter-clockwise seen from outside.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.h"

namespace glint {

enum class SurfaceKind {
  kSphereUV,   // radius; resolution_u segments around y, resolution_v rings
  kIcosphere,  // radius; subdivisions of the icosahedron
  kEllipsoid,  // radii (x, y, z); UV tessellation
  kTorus,      // major radius about y, minor radius
  kCylinder,   // radius, height along y, open ends (boundary)
  kPlane,      // size x size in the xz plane, normal +y, resolution_u x resolution_v quads
  kSaddle,     // y = (x^2 - z^2) * saddle_scale over [-size/2, size/2]^2, normal towards +y
  kTorusKnot,  // (p, q) torus knot of major/minor radius, tube of tube_radius
};

struct SurfaceParams {
  SurfaceKind kind = SurfaceKind::kSphereUV;
  double radius = 1.0;
  glm::dvec3 radii = glm::dvec3(1.0);
  double major_radius = 1.0, minor_radius = 0.35;
  double height = 2.0, size = 2.0, saddle_scale = 1.0;
  int knot_p = 2, knot_q = 3;
  double tube_radius = 0.25;
  int resolution_u = 64, resolution_v = 32, subdivisions = 4;
};

struct SurfaceFrame {
  glm::dvec3 position{0}, normal{0};
  double kappa_max = 0, kappa_min = 0;
  glm::dvec3 e_max{0}, e_min{0};
  bool umbilic = false;
};

struct ProceduralMesh {
  TriangleMesh mesh;                // normals are the exact surface normals
  std::vector<SurfaceFrame> truth;  // #V exact geometry at each vertex
};

// Throws InputError (file = "procedural <kind>") on parameters out of range.
ProceduralMesh make_procedural(const SurfaceParams& params);

// "sphere", "icosphere", "ellipsoid", "torus", "cylinder", "plane", "saddle", "torus_knot".
const char* surface_kind_name(SurfaceKind kind);
bool parse_surface_kind(const std::string& name, SurfaceKind* kind);

}  // namespace glint
