#include "glint/mesh/procedural.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "glint/core/error.h"

namespace glint::mesh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// Upper bound on vertices: keeps a typo in a scene file from allocating gigabytes.
constexpr int64_t kMaxVertices = int64_t{1} << 24;

// ---- the principal frame from a shape operator -------------------------------------------

// A tangent unit vector at normal n, chosen from the world axis least aligned with n so it
// is well conditioned and depends on n only.
glm::dvec3 reference_tangent(const glm::dvec3& n) {
  const glm::dvec3 a =
      std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
          ? glm::dvec3(1, 0, 0)
          : (std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  return glm::normalize(a - glm::dot(a, n) * n);
}

// S: the shape operator as a symmetric 3x3 map on the tangent plane at n (dn = S dx, so a
// convex surface with outward normal has positive curvature). Fills the curvatures, the
// directions (e_max, e_min, n right-handed) and the umbilic flag.
void set_principal(const glm::dmat3& S, SurfaceFrame* f) {
  const glm::dvec3 t1 = reference_tangent(f->normal);
  const glm::dvec3 t2 = glm::cross(f->normal, t1);
  // The 2x2 matrix of S in the orthonormal tangent basis (t1, t2); symmetrised against
  // rounding.
  const double a = glm::dot(t1, S * t1), c = glm::dot(t2, S * t2);
  const double b = 0.5 * (glm::dot(t1, S * t2) + glm::dot(t2, S * t1));
  const double mean = 0.5 * (a + c);
  const double half_gap = std::hypot(0.5 * (a - c), b);
  f->kappa_max = mean + half_gap;
  f->kappa_min = mean - half_gap;
  // Umbilic when the two curvatures agree to rounding, relative to their size.
  f->umbilic = half_gap <= 1e-10 * (std::abs(mean) + half_gap) || half_gap == 0.0;
  if (f->umbilic) {
    f->kappa_max = f->kappa_min = mean;
    f->e_max = t1;
  } else {
    const double phi = 0.5 * std::atan2(2.0 * b, a - c);
    f->e_max = glm::normalize(std::cos(phi) * t1 + std::sin(phi) * t2);
  }
  f->e_min = glm::cross(f->normal, f->e_max);
}

// Shape operator of the implicit surface F = 0 at a point with gradient g and Hessian H,
// normal g/|g|: dn = P H dx / |g| with P the tangent projector.
glm::dmat3 implicit_shape_operator(const glm::dvec3& g, const glm::dmat3& H) {
  const glm::dvec3 n = glm::normalize(g);
  const glm::dmat3 P = glm::dmat3(1.0) - glm::outerProduct(n, n);
  return P * H * P / glm::length(g);
}

// ---- each surface's exact frame at parameters (u, v) in [0, 1]^2 ---------------------------

using FrameFn = std::function<SurfaceFrame(double u, double v)>;

SurfaceFrame sphere_frame(double R, double u, double v) {
  const double phi = kTwoPi * u, theta = kPi * v;  // phi around y, theta from +y
  SurfaceFrame f;
  f.normal =
      glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
  f.position = R * f.normal;
  const glm::dmat3 P = glm::dmat3(1.0) - glm::outerProduct(f.normal, f.normal);
  set_principal(P / R, &f);
  return f;
}

SurfaceFrame ellipsoid_frame(const glm::dvec3& r, double u, double v) {
  const double phi = kTwoPi * u, theta = kPi * v;
  SurfaceFrame f;
  f.position = glm::dvec3(r.x * std::sin(theta) * std::cos(phi), r.y * std::cos(theta),
                          r.z * std::sin(theta) * std::sin(phi));
  // F = x^2/a^2 + y^2/b^2 + z^2/c^2 - 1: regular at the poles, unlike the (u, v) chart.
  const glm::dvec3 g = 2.0 * f.position / (r * r);
  glm::dmat3 H(0.0);
  H[0][0] = 2.0 / (r.x * r.x);
  H[1][1] = 2.0 / (r.y * r.y);
  H[2][2] = 2.0 / (r.z * r.z);
  f.normal = glm::normalize(g);
  set_principal(implicit_shape_operator(g, H), &f);
  return f;
}

SurfaceFrame torus_frame(double R, double r, double u, double v) {
  const double phi = kTwoPi * u, psi = kTwoPi * v;  // phi around y, psi around the tube
  SurfaceFrame f;
  const glm::dvec3 radial(std::cos(phi), 0.0, std::sin(phi));
  f.normal = std::cos(psi) * radial + glm::dvec3(0, std::sin(psi), 0);
  f.position = R * radial + r * f.normal;
  // Closed form: 1/r across the tube (meridian circles), cos(psi)/(R + r cos psi) along it.
  const glm::dvec3 across = glm::dvec3(0, std::cos(psi), 0) - std::sin(psi) * radial;
  const glm::dvec3 along(-std::sin(phi), 0.0, std::cos(phi));
  const glm::dmat3 S = (1.0 / r) * glm::outerProduct(across, across) +
                       (std::cos(psi) / (R + r * std::cos(psi))) * glm::outerProduct(along, along);
  set_principal(S, &f);
  return f;
}

SurfaceFrame cylinder_frame(double R, double height, double u, double v) {
  const double phi = kTwoPi * u;
  SurfaceFrame f;
  f.normal = glm::dvec3(std::cos(phi), 0.0, std::sin(phi));
  f.position = R * f.normal + glm::dvec3(0, (v - 0.5) * height, 0);
  const glm::dvec3 around(-std::sin(phi), 0.0, std::cos(phi));
  set_principal(glm::outerProduct(around, around) / R, &f);  // 1/R around, 0 along y
  return f;
}

SurfaceFrame plane_frame(double size, double u, double v) {
  SurfaceFrame f;
  f.position = glm::dvec3((u - 0.5) * size, 0.0, (v - 0.5) * size);
  f.normal = glm::dvec3(0, 1, 0);
  set_principal(glm::dmat3(0.0), &f);
  return f;
}

SurfaceFrame saddle_frame(double size, double s, double u, double v) {
  const double x = (u - 0.5) * size, z = (v - 0.5) * size;
  SurfaceFrame f;
  f.position = glm::dvec3(x, s * (x * x - z * z), z);
  // F = y - s (x^2 - z^2): gradient towards +y.
  const glm::dvec3 g(-2.0 * s * x, 1.0, 2.0 * s * z);
  glm::dmat3 H(0.0);
  H[0][0] = -2.0 * s;
  H[2][2] = 2.0 * s;
  f.normal = glm::normalize(g);
  set_principal(implicit_shape_operator(g, H), &f);
  return f;
}

// (p, q) torus knot on the torus of major radius R (about y) and minor radius r:
// c(t) = ((R + r cos qt) cos pt, r sin qt, (R + r cos qt) sin pt), t in [0, 2 pi).
struct KnotCurve {
  int p, q;
  double R, r;
  // c, c', c'' at t, exact.
  void eval(double t, glm::dvec3* c, glm::dvec3* d1, glm::dvec3* d2) const {
    const double cp = std::cos(p * t), sp = std::sin(p * t);
    const double cq = std::cos(q * t), sq = std::sin(q * t);
    const double rho = R + r * cq, drho = -r * q * sq, ddrho = -r * q * q * cq;
    *c = glm::dvec3(rho * cp, r * sq, rho * sp);
    *d1 = glm::dvec3(drho * cp - rho * p * sp, r * q * cq, drho * sp + rho * p * cp);
    *d2 = glm::dvec3(ddrho * cp - 2.0 * drho * p * sp - rho * p * p * cp, -r * q * q * sq,
                     ddrho * sp + 2.0 * drho * p * cp - rho * p * p * sp);
  }
  double curvature(double t) const {
    glm::dvec3 c, d1, d2;
    eval(t, &c, &d1, &d2);
    const double s = glm::length(d1);
    return glm::length(glm::cross(d1, d2)) / (s * s * s);
  }
};

// Tube of radius a around the knot, Frenet frame (periodic, since the curve is closed and
// its curvature never vanishes). Normal n = cos(theta) N + sin(theta) B; the meridian
// circles are lines of curvature 1/a (n = (x - c)/a), the orthogonal direction T has
// curvature -kappa cos(theta) / (1 - a kappa cos(theta)), whatever the torsion.
SurfaceFrame knot_frame(const KnotCurve& curve, double a, double u, double v) {
  const double t = kTwoPi * u, theta = kTwoPi * v;
  glm::dvec3 c, d1, d2;
  curve.eval(t, &c, &d1, &d2);
  const glm::dvec3 T = glm::normalize(d1);
  const glm::dvec3 b = glm::cross(d1, d2);
  const glm::dvec3 B = glm::normalize(b);
  const glm::dvec3 N = glm::cross(B, T);
  const double speed = glm::length(d1);
  const double kappa = glm::length(b) / (speed * speed * speed);
  SurfaceFrame f;
  f.normal = std::cos(theta) * N + std::sin(theta) * B;
  f.position = c + a * f.normal;
  const glm::dvec3 around = -std::sin(theta) * N + std::cos(theta) * B;
  const double kappa_along = -kappa * std::cos(theta) / (1.0 - a * kappa * std::cos(theta));
  const glm::dmat3 S =
      (1.0 / a) * glm::outerProduct(around, around) + kappa_along * glm::outerProduct(T, T);
  set_principal(S, &f);
  return f;
}

// ---- validation ---------------------------------------------------------------------------

struct Checker {
  std::string file;
  void positive(double x, const char* name) const {
    if (!(std::isfinite(x) && x > 0.0))
      throw InputError(file, name, "must be a finite number > 0 (got " + std::to_string(x) + ")");
  }
  void finite(double x, const char* name) const {
    if (!std::isfinite(x)) throw InputError(file, name, "must be finite");
  }
  void at_least(int x, int lo, const char* name) const {
    if (x < lo)
      throw InputError(file, name,
                       "must be >= " + std::to_string(lo) + " (got " + std::to_string(x) + ")");
  }
  void vertex_budget(int64_t nv) const {
    if (nv > kMaxVertices)
      throw InputError(
          file, "resolution",
          "too many vertices (" + std::to_string(nv) + " > " + std::to_string(kMaxVertices) + ")");
  }
};

// ---- tessellation -------------------------------------------------------------------------

// A (nu x nv)-quad grid over [0,1]^2. A periodic direction wraps its last column onto the
// first (one shared seam vertex, so the mesh is watertight there). poles: v = 0 and v = 1
// are single vertices (sphere-like), joined by triangle fans.
ProceduralMesh tessellate_grid(const FrameFn& frame, int nu, int nv, bool periodic_u,
                               bool periodic_v, bool poles) {
  ProceduralMesh out;
  const int cols = periodic_u ? nu : nu + 1;
  const int rows_v = periodic_v ? nv : nv + 1;
  auto add = [&](double u, double v) {
    out.truth.push_back(frame(u, v));
    return static_cast<int32_t>(out.truth.size() - 1);
  };
  std::vector<int32_t> index(static_cast<size_t>(cols) * rows_v, -1);
  int32_t north = -1, south = -1;
  if (poles) north = add(0.0, 0.0);
  for (int j = 0; j < rows_v; ++j) {
    if (poles && (j == 0 || j == nv)) continue;
    for (int i = 0; i < cols; ++i)
      index[static_cast<size_t>(j) * cols + i] =
          add(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
  }
  if (poles) south = add(0.0, 1.0);
  auto at = [&](int i, int j) -> int32_t {
    if (poles && j == 0) return north;
    if (poles && j == nv) return south;
    if (periodic_u) i %= nu;
    if (periodic_v) j %= nv;
    return index[static_cast<size_t>(j) * cols + i];
  };
  auto& tris = out.mesh.triangles;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (poles && j == 0) {
        tris.push_back({a, c, d});  // fan around the north pole (a == b)
      } else if (poles && j == nv - 1) {
        tris.push_back({a, b, c});  // fan around the south pole (c == d)
      } else {
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
      }
    }
  }
  return out;
}

// Subdivided icosahedron on the sphere of radius R; midpoints are cached per edge so that
// neighbouring triangles share them (watertight), in a std::map (deterministic order).
ProceduralMesh tessellate_icosphere(double R, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> p = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                               {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                               {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& x : p) x = glm::normalize(x);
  std::vector<std::array<int32_t, 3>> tris = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& t : tris)  // make every base face counter-clockwise seen from outside
    if (glm::dot(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]), p[t[0]] + p[t[1]] + p[t[2]]) <
        0.0)
      std::swap(t[1], t[2]);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int32_t, int32_t>, int32_t> midpoint;
    auto mid = [&](int32_t a, int32_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      p.push_back(glm::normalize(p[a] + p[b]));
      const auto m = static_cast<int32_t>(p.size() - 1);
      midpoint.emplace(key, m);
      return m;
    };
    std::vector<std::array<int32_t, 3>> next;
    next.reserve(tris.size() * 4);
    for (const auto& t : tris) {
      const int32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  ProceduralMesh out;
  out.mesh.triangles = std::move(tris);
  for (const auto& n : p) {
    SurfaceFrame f;
    f.normal = n;
    f.position = R * n;
    set_principal((glm::dmat3(1.0) - glm::outerProduct(n, n)) / R, &f);
    out.truth.push_back(f);
  }
  return out;
}

// Orients a grid tessellation outward: the (u, v) chart of some surfaces runs clockwise,
// which one global decision fixes (sum over all faces, so no single sliver decides).
void orient_outward(ProceduralMesh* m) {
  double score = 0.0;
  for (const auto& t : m->mesh.triangles) {
    const auto& a = m->truth[t[0]];
    const auto& b = m->truth[t[1]];
    const auto& c = m->truth[t[2]];
    score += glm::dot(glm::cross(b.position - a.position, c.position - a.position),
                      a.normal + b.normal + c.normal);
  }
  if (score < 0.0)
    for (auto& t : m->mesh.triangles) std::swap(t[1], t[2]);
}

std::string describe(const SurfaceParams& s) {
  std::string d = std::string("procedural ") + surface_kind_name(s.kind);
  return d;
}

}  // namespace

const char* surface_kind_name(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kSphereUV:
      return "sphere";
    case SurfaceKind::kIcosphere:
      return "icosphere";
    case SurfaceKind::kEllipsoid:
      return "ellipsoid";
    case SurfaceKind::kTorus:
      return "torus";
    case SurfaceKind::kCylinder:
      return "cylinder";
    case SurfaceKind::kPlane:
      return "plane";
    case SurfaceKind::kSaddle:
      return "saddle";
    case SurfaceKind::kTorusKnot:
      return "torus_knot";
  }
  return "unknown";
}

bool parse_surface_kind(const std::string& name, SurfaceKind* kind) {
  static constexpr SurfaceKind kAll[] = {SurfaceKind::kSphereUV,  SurfaceKind::kIcosphere,
                                         SurfaceKind::kEllipsoid, SurfaceKind::kTorus,
                                         SurfaceKind::kCylinder,  SurfaceKind::kPlane,
                                         SurfaceKind::kSaddle,    SurfaceKind::kTorusKnot};
  for (SurfaceKind k : kAll) {
    if (name == surface_kind_name(k)) {
      if (kind) *kind = k;
      return true;
    }
  }
  return false;
}

SurfaceParams default_surface_params(SurfaceKind kind) {
  SurfaceParams s;
  s.kind = kind;
  if (kind == SurfaceKind::kTorusKnot) {
    s.resolution_u = 60;  // 60 x 24 x 2 = 2,880 triangles, the paper's knot (Table 1)
    s.resolution_v = 24;
  } else if (kind == SurfaceKind::kPlane || kind == SurfaceKind::kSaddle) {
    s.resolution_u = s.resolution_v = 32;
  }
  return s;
}

// The frame function of each analytic kind (all but the icosphere, which has no (u, v)
// tessellation; its exact geometry is the sphere's).
static FrameFn frame_function(const SurfaceParams& s) {
  switch (s.kind) {
    case SurfaceKind::kSphereUV:
    case SurfaceKind::kIcosphere:
      return [R = s.radius](double u, double v) { return sphere_frame(R, u, v); };
    case SurfaceKind::kEllipsoid:
      return [r = s.radii](double u, double v) { return ellipsoid_frame(r, u, v); };
    case SurfaceKind::kTorus:
      return [R = s.major_radius, r = s.minor_radius](double u, double v) {
        return torus_frame(R, r, u, v);
      };
    case SurfaceKind::kCylinder:
      return
          [R = s.radius, h = s.height](double u, double v) { return cylinder_frame(R, h, u, v); };
    case SurfaceKind::kPlane:
      return [size = s.size](double u, double v) { return plane_frame(size, u, v); };
    case SurfaceKind::kSaddle:
      return [size = s.size, k = s.saddle_scale](double u, double v) {
        return saddle_frame(size, k, u, v);
      };
    case SurfaceKind::kTorusKnot: {
      const KnotCurve curve{s.knot_p, s.knot_q, s.major_radius, s.minor_radius};
      return [curve, a = s.tube_radius](double u, double v) { return knot_frame(curve, a, u, v); };
    }
  }
  throw std::logic_error("frame_function: unknown surface kind");
}

static void validate(const SurfaceParams& s) {
  const Checker check{describe(s)};
  const int64_t nu = s.resolution_u, nv = s.resolution_v;
  switch (s.kind) {
    case SurfaceKind::kSphereUV:
      check.positive(s.radius, "radius");
      check.at_least(s.resolution_u, 3, "resolution_u");
      check.at_least(s.resolution_v, 3, "resolution_v");
      check.vertex_budget(nu * nv);
      break;
    case SurfaceKind::kIcosphere:
      check.positive(s.radius, "radius");
      check.at_least(s.subdivisions, 0, "subdivisions");
      if (s.subdivisions > 10)
        throw InputError(check.file, "subdivisions", "must be <= 10 (20 * 4^10 faces)");
      break;
    case SurfaceKind::kEllipsoid:
      check.positive(s.radii.x, "radii.x");
      check.positive(s.radii.y, "radii.y");
      check.positive(s.radii.z, "radii.z");
      check.at_least(s.resolution_u, 3, "resolution_u");
      check.at_least(s.resolution_v, 3, "resolution_v");
      check.vertex_budget(nu * nv);
      break;
    case SurfaceKind::kTorus:
      check.positive(s.major_radius, "major_radius");
      check.positive(s.minor_radius, "minor_radius");
      if (!(s.minor_radius < s.major_radius))
        throw InputError(check.file, "minor_radius",
                         "must be < major_radius (a ring torus; horn and spindle tori "
                         "self-intersect)");
      check.at_least(s.resolution_u, 3, "resolution_u");
      check.at_least(s.resolution_v, 3, "resolution_v");
      check.vertex_budget(nu * nv);
      break;
    case SurfaceKind::kCylinder:
      check.positive(s.radius, "radius");
      check.positive(s.height, "height");
      check.at_least(s.resolution_u, 3, "resolution_u");
      check.at_least(s.resolution_v, 1, "resolution_v");
      check.vertex_budget(nu * (nv + 1));
      break;
    case SurfaceKind::kPlane:
    case SurfaceKind::kSaddle:
      check.positive(s.size, "size");
      check.finite(s.saddle_scale, "saddle_scale");
      check.at_least(s.resolution_u, 1, "resolution_u");
      check.at_least(s.resolution_v, 1, "resolution_v");
      check.vertex_budget((nu + 1) * (nv + 1));
      break;
    case SurfaceKind::kTorusKnot: {
      check.at_least(s.knot_p, 1, "knot_p");
      check.at_least(s.knot_q, 1, "knot_q");
      if (std::gcd(s.knot_p, s.knot_q) != 1)
        throw InputError(check.file, "knot_q",
                         "knot_p and knot_q must be coprime (else the curve is a torus link "
                         "traced over itself)");
      check.positive(s.major_radius, "major_radius");
      check.positive(s.minor_radius, "minor_radius");
      if (!(s.minor_radius < s.major_radius))
        throw InputError(check.file, "minor_radius", "must be < major_radius");
      check.positive(s.tube_radius, "tube_radius");
      check.at_least(s.resolution_u, 3, "resolution_u");
      check.at_least(s.resolution_v, 3, "resolution_v");
      check.vertex_budget(nu * nv);
      // Local embedding: the tube folds where tube_radius * kappa >= 1. Global embedding:
      // strands farther apart than half a tube turn along the curve must stay 2 tube radii
      // apart. Both sampled densely (the curve is smooth; 2048 samples is far finer than
      // any feature of a torus knot with small p, q).
      const KnotCurve curve{s.knot_p, s.knot_q, s.major_radius, s.minor_radius};
      const int n = 2048;
      std::vector<glm::dvec3> c(n);
      std::vector<double> arc(n + 1, 0.0);
      double kappa_max = 0.0, kappa_low = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const double t = kTwoPi * i / n;
        glm::dvec3 d1, d2;
        curve.eval(t, &c[i], &d1, &d2);
        kappa_max = std::max(kappa_max, curve.curvature(t));
        kappa_low = std::min(kappa_low, curve.curvature(t));
        arc[i + 1] = arc[i] + glm::length(d1) * kTwoPi / n;
      }
      // The Frenet frame needs a curvature that never vanishes (torus knots bend everywhere;
      // this guards the formula, not a case seen in practice).
      if (!(kappa_low > 1e-9 * kappa_max))
        throw InputError(check.file, "knot_q", "the knot is straight somewhere: no Frenet frame");
      if (!(s.tube_radius * kappa_max < 0.95))
        throw InputError(check.file, "tube_radius",
                         "too large: the tube folds over itself where the knot bends (tube_radius "
                         "* max curvature = " +
                             std::to_string(s.tube_radius * kappa_max) + ", must be < 0.95)");
      const double length = arc[n];
      const double min_arc = kPi * s.tube_radius * 2.0;
      // Bucket the samples in cells of size 2 tube_radius: close pairs lie in neighbouring
      // cells, so the check is O(n) rather than O(n^2) (surface_frame_at validates per call).
      const double cell = 2.0 * s.tube_radius;
      std::map<std::array<int64_t, 3>, std::vector<int>> grid;
      auto key = [&](const glm::dvec3& x) {
        return std::array<int64_t, 3>{static_cast<int64_t>(std::floor(x.x / cell)),
                                      static_cast<int64_t>(std::floor(x.y / cell)),
                                      static_cast<int64_t>(std::floor(x.z / cell))};
      };
      for (int i = 0; i < n; ++i) grid[key(c[i])].push_back(i);
      for (int i = 0; i < n; ++i) {
        const auto k = key(c[i]);
        for (int64_t dx = -1; dx <= 1; ++dx)
          for (int64_t dy = -1; dy <= 1; ++dy)
            for (int64_t dz = -1; dz <= 1; ++dz) {
              const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
              if (it == grid.end()) continue;
              for (int j : it->second) {
                if (j <= i) continue;
                const double along = std::min(arc[j] - arc[i], length - (arc[j] - arc[i]));
                const double d = glm::length(c[i] - c[j]);
                if (along > min_arc && d < 2.0 * s.tube_radius)
                  throw InputError(check.file, "tube_radius",
                                   "too large: the tube intersects itself (strands " +
                                       std::to_string(d) + " apart)");
              }
            }
      }
      break;
    }
  }
}

SurfaceFrame surface_frame_at(const SurfaceParams& params, double u, double v) {
  validate(params);
  return frame_function(params)(u, v);
}

ProceduralMesh make_procedural(const SurfaceParams& s) {
  validate(s);
  ProceduralMesh out;
  const int nu = s.resolution_u, nv = s.resolution_v;
  switch (s.kind) {
    case SurfaceKind::kIcosphere:
      out = tessellate_icosphere(s.radius, s.subdivisions);
      break;
    case SurfaceKind::kSphereUV:
    case SurfaceKind::kEllipsoid:
      out = tessellate_grid(frame_function(s), nu, nv, true, false, true);
      break;
    case SurfaceKind::kTorus:
    case SurfaceKind::kTorusKnot:
      out = tessellate_grid(frame_function(s), nu, nv, true, true, false);
      break;
    case SurfaceKind::kCylinder:
      out = tessellate_grid(frame_function(s), nu, nv, true, false, false);
      break;
    case SurfaceKind::kPlane:
    case SurfaceKind::kSaddle:
      out = tessellate_grid(frame_function(s), nu, nv, false, false, false);
      break;
  }
  orient_outward(&out);
  out.mesh.positions.reserve(out.truth.size());
  out.mesh.normals.reserve(out.truth.size());
  for (const auto& f : out.truth) {
    out.mesh.positions.push_back(f.position);
    out.mesh.normals.push_back(f.normal);
  }
  out.mesh.source = describe(s);
  return out;
}

MeshCounts procedural_counts(const SurfaceParams& s) {
  validate(s);
  const int64_t nu = s.resolution_u, nv = s.resolution_v;
  // tessellate_grid's loops, counted: cols x rows vertices (a periodic direction has no
  // closing column or row; the poles replace the first and last row by one vertex each),
  // two triangles per quad except one in each pole's fan.
  const auto grid = [&](bool periodic_u, bool periodic_v, bool poles) {
    const int64_t cols = periodic_u ? nu : nu + 1, rows = periodic_v ? nv : nv + 1;
    if (poles) return MeshCounts{cols * (rows - 2) + 2, 2 * nu + 2 * nu * (nv - 2)};
    return MeshCounts{cols * rows, 2 * nu * nv};
  };
  switch (s.kind) {
    case SurfaceKind::kIcosphere: {  // each subdivision: 4x the faces, + one vertex per edge
      const int64_t four = int64_t(1) << (2 * s.subdivisions);
      return {10 * four + 2, 20 * four};
    }
    case SurfaceKind::kSphereUV:
    case SurfaceKind::kEllipsoid:
      return grid(true, false, true);
    case SurfaceKind::kTorus:
    case SurfaceKind::kTorusKnot:
      return grid(true, true, false);
    case SurfaceKind::kCylinder:
      return grid(true, false, false);
    case SurfaceKind::kPlane:
    case SurfaceKind::kSaddle:
      return grid(false, false, false);
  }
  return {};
}

}  // namespace glint::mesh
