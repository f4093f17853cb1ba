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
//  - Closed surfaces (sphere, icosphere, ellipsoid, torus, torus knot) are watertight: a
//    seam or pole is ONE vertex index shared by all its triangles; every edge is shared by
//    exactly two triangles. The UV sphere and ellipsoid close each pole with a triangle fan
//    (no zero-area triangles). Cylinder, plane and saddle have a boundary.
//  - Tessellation: a (u, v) grid over [0, 1]^2 (see surface_frame_at for each chart),
//    resolution_u x resolution_v cells split into two triangles each, except the pole rows of
//    the UV sphere / ellipsoid (one fan triangle per cell). Counts:
//      sphere, ellipsoid: #V = nu (nv - 1) + 2, #F = 2 nu (nv - 1); nu, nv >= 3
//      torus, torus knot: #V = nu nv, #F = 2 nu nv; nu, nv >= 3
//      cylinder:          #V = nu (nv + 1), #F = 2 nu nv; nu >= 3, nv >= 1
//      plane, saddle:     #V = (nu + 1)(nv + 1), #F = 2 nu nv; nu, nv >= 1
//      icosphere:         #F = 20 * 4^subdivisions, 0 <= subdivisions <= 10
//  - Exactness: positions, normals and curvatures are closed forms (sphere 1/R; cylinder
//    1/R around and 0 along y; torus 1/minor across the tube and cos(psi)/(R + r cos psi)
//    along it; ellipsoid and saddle from the shape operator P H P / |grad F| of their implicit
//    equation F = 0; the torus-knot tube from the knot's exact derivatives and its Frenet
//    frame: 1/tube_radius around the tube, -k cos(theta) / (1 - tube_radius k cos(theta))
//    along the curve, k the knot's curvature). Only rounding error (~1e-15 relative).
//
// What it does not do: render-time state, UVs for texturing, caps on the cylinder.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.h"

namespace glint::mesh {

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

// Throws InputError (file = "procedural <kind>", place = the parameter's name) on parameters
// out of range: lengths not finite or <= 0, resolutions below the minimum above, more than
// 2^24 vertices, minor_radius >= major_radius (torus, knot), knot_p and knot_q not coprime
// or < 1, a tube_radius at which the knot's tube folds (tube_radius * max curvature >= 0.95)
// or meets itself (two strands, more than 2 pi tube_radius apart along the curve, closer than
// 2 tube_radius; sampled at 2,048 points).
ProceduralMesh make_procedural(const SurfaceParams& params);

// The vertex and triangle counts make_procedural(params) gives, without building anything
// (the same checks first: the same InputError for parameters it refuses).
MeshCounts procedural_counts(const SurfaceParams& params);

// SurfaceParams for `kind` with that kind's default resolution: the torus knot gets
// resolution 60 x 24 = 2,880 triangles (the paper's knot, docs/method.md Table 1), plane and
// saddle 32 x 32; the others keep SurfaceParams' defaults.
SurfaceParams default_surface_params(SurfaceKind kind);

// The exact frame at chart parameters (u, v) in [0, 1]^2, the same chart the tessellation
// samples (grid vertex (i, j) is at u = i / resolution_u, v = j / resolution_v). Charts:
//   sphere, icosphere: phi = 2 pi u around y (from +x towards +z), theta = pi v from +y;
//   ellipsoid: the sphere's angles scaled by radii; torus: phi = 2 pi u around y,
//   psi = 2 pi v around the tube (psi = 0 on the outer equator); cylinder: phi = 2 pi u,
//   y = (v - 1/2) height; plane, saddle: x = (u - 1/2) size, z = (v - 1/2) size;
//   torus knot: curve parameter t = 2 pi u of c(t) = ((R + r cos qt) cos pt, r sin qt,
//   (R + r cos qt) sin pt), theta = 2 pi v around the tube from the principal normal.
// Validates params as make_procedural does. For tests and for exact reference values.
SurfaceFrame surface_frame_at(const SurfaceParams& params, double u, double v);

// "sphere", "icosphere", "ellipsoid", "torus", "cylinder", "plane", "saddle", "torus_knot".
const char* surface_kind_name(SurfaceKind kind);
bool parse_surface_kind(const std::string& name, SurfaceKind* kind);

}  // namespace glint::mesh
