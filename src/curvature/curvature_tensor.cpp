#include "glint/curvature/curvature_tensor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "ball_geometry.h"
#include "glint/core/error.h"
#include "glint/curvature/principal_frame.h"

namespace glint {
namespace {

bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Per-face data computed once: unit normal, area, and whether the face is degenerate (zero
// area relative to its size, a repeated index, or a non-finite corner).
struct FaceData {
  std::vector<glm::dvec3> normal;
  std::vector<double> area;
  std::vector<uint8_t> degenerate;
  // Per half-edge (3 t + k): signed dihedral angle, 0 on boundary/degenerate edges.
  std::vector<double> beta;
  // Per half-edge: 1 when the face across has the same orientation of this edge.
  std::vector<uint8_t> inconsistent;
  // Per half-edge: beta * ê êᵀ (xx xy xz yy yz zz) and |e|, so that the per-vertex loop is six
  // multiply-adds per edge (both half-edges of an edge hold the same values).
  std::vector<std::array<double, 6>> edge_tensor;
  std::vector<double> edge_length;
};

FaceData face_data(const TriangleMesh& mesh, const MeshAdjacency& adj, bool unsigned_dihedral,
                   ThreadPool& pool) {
  const int64_t nf = mesh.triangle_count();
  FaceData fd;
  fd.normal.assign(nf, glm::dvec3(0));
  fd.area.assign(nf, 0);
  fd.degenerate.assign(nf, 0);
  fd.beta.assign(3 * nf, 0);
  fd.inconsistent.assign(3 * nf, 0);
  fd.edge_tensor.assign(3 * nf, {});
  fd.edge_length.assign(3 * nf, 0);
  const auto& P = mesh.positions;
  parallel_for(pool, nf, 4096, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t) {
      const auto& tri = mesh.triangles[t];
      const glm::dvec3 &a = P[tri[0]], &b = P[tri[1]], &c = P[tri[2]];
      const glm::dvec3 cr = glm::cross(b - a, c - a);
      const double len = glm::length(cr);
      const double longest2 =
          std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
      // Relative threshold: scale invariant, and catches collinear corners that round to a
      // tiny but non-zero cross product.
      const bool degenerate = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
                              !std::isfinite(len) || !(len > 1e-14 * longest2);
      fd.degenerate[t] = degenerate;
      if (!degenerate) {
        fd.normal[t] = cr / len;
        fd.area[t] = 0.5 * len;
      }
    }
  });
  const auto& nb = adj.triangle_neighbors;
  parallel_for(pool, nf, 4096, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t) {
      for (int k = 0; k < 3; ++k) {
        const int32_t o = nb[t][k];
        if (o < 0 || fd.degenerate[t] || fd.degenerate[o]) continue;
        const int32_t va = mesh.triangles[t][k], vb = mesh.triangles[t][(k + 1) % 3];
        // Orientation: a consistent neighbour runs the edge vb -> va.
        bool same = false;
        for (int j = 0; j < 3; ++j)
          if (mesh.triangles[o][j] == va && mesh.triangles[o][(j + 1) % 3] == vb) same = true;
        fd.inconsistent[3 * t + k] = same;
        const glm::dvec3 n1 = fd.normal[t];
        const glm::dvec3 n2 = same ? -fd.normal[o] : fd.normal[o];  // as if oriented like t
        const glm::dvec3 cr = glm::cross(n1, n2);
        // atan2 keeps full precision near 0, where acos(n1 . n2) loses half the digits.
        double beta = std::atan2(glm::length(cr), glm::dot(n1, n2));
        // Convex (outward normals turning away from each other across the edge) when
        // (n1 x n2) points along the edge as it runs in t.
        if (!unsigned_dihedral && glm::dot(cr, P[vb] - P[va]) < 0) beta = -beta;
        fd.beta[3 * t + k] = beta;
        // The same unit vector from either side: orient it from the lower vertex index.
        const glm::dvec3 e = va < vb ? P[vb] - P[va] : P[va] - P[vb];
        const double len = glm::length(e);
        fd.edge_length[3 * t + k] = len;
        if (!(len > 0)) continue;
        const glm::dvec3 u = e / len;
        fd.edge_tensor[3 * t + k] = {beta * u.x * u.x, beta * u.x * u.y, beta * u.x * u.z,
                                     beta * u.y * u.y, beta * u.y * u.z, beta * u.z * u.z};
      }
    }
  });
  return fd;
}

std::vector<glm::dvec3> vertex_normals(const TriangleMesh& mesh, const MeshAdjacency& adj,
                                       const FaceData& fd) {
  const int64_t nv = mesh.vertex_count();
  if (static_cast<int64_t>(mesh.normals.size()) == nv) {
    bool ok = true;
    for (const auto& n : mesh.normals) ok = ok && finite3(n) && glm::dot(n, n) > 0.25;
    if (ok) return mesh.normals;
  }
  // Angle-weighted normals (Thürmer and Wüthrich), in the CSR order: deterministic.
  std::vector<glm::dvec3> out(nv, glm::dvec3(0));
  for (int64_t v = 0; v < nv; ++v) {
    glm::dvec3 sum(0);
    for (int32_t i = adj.vertex_triangle_offsets[v]; i < adj.vertex_triangle_offsets[v + 1]; ++i) {
      const int32_t t = adj.vertex_triangles[i];
      if (fd.degenerate[t]) continue;
      const auto& tri = mesh.triangles[t];
      int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      const glm::dvec3 p = mesh.positions[v];
      const glm::dvec3 e1 = mesh.positions[tri[(k + 1) % 3]] - p;
      const glm::dvec3 e2 = mesh.positions[tri[(k + 2) % 3]] - p;
      const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
      sum += angle * fd.normal[t];
    }
    const double len = glm::length(sum);
    out[v] = len > 0 && std::isfinite(len) ? sum / len : glm::dvec3(0, 0, 1);
  }
  return out;
}

// Scratch for one chunk of vertices: stamps instead of clearing per vertex.
struct Scratch {
  std::vector<int32_t> vertex_stamp, triangle_stamp;
  std::vector<int32_t> queue, ball;
  int32_t epoch = 0;
};

struct VertexResult {
  std::array<double, 9> tensor{};
  SkipReason skip{};
  bool skipped = false, boundary = false;
};

VertexResult vertex_tensor(const TriangleMesh& mesh, const MeshAdjacency& adj, const FaceData& fd,
                           int32_t v, double radius, bool exact, Scratch& s) {
  VertexResult out;
  const auto& P = mesh.positions;
  const glm::dvec3 center = P[v];
  if (!finite3(center)) {
    out.skipped = true;
    out.skip = SkipReason::kNonFinite;
    return out;
  }
  const int32_t epoch = ++s.epoch;
  const double r2 = radius * radius;
  s.queue.clear();
  s.ball.clear();
  s.queue.push_back(v);
  s.vertex_stamp[v] = epoch;
  // Breadth-first over vertices inside the sphere; every non-degenerate triangle touching a
  // reached vertex joins B (method.md §1), so the walk never jumps to another sheet.
  // The exact variant also walks on from every triangle that meets the sphere without a
  // corner inside it (an edge passing through the ball), through its corners' fans, so that
  // the clipped areas and lengths cover the whole of B.
  for (size_t qi = 0; qi < s.queue.size(); ++qi) {
    const int32_t u = s.queue[qi];
    for (int32_t i = adj.vertex_triangle_offsets[u]; i < adj.vertex_triangle_offsets[u + 1]; ++i) {
      const int32_t t = adj.vertex_triangles[i];
      if (fd.degenerate[t] || s.triangle_stamp[t] == epoch) continue;
      const auto& tri = mesh.triangles[t];
      // In the paper's variant every queued vertex is inside, so t has a corner inside.
      bool corner_inside = !exact;
      for (int j = 0; j < 3 && !corner_inside; ++j) {
        const glm::dvec3 d = P[tri[j]] - center;
        corner_inside = glm::dot(d, d) <= r2;
      }
      if (!corner_inside &&
          !(exact && detail::triangle_meets_ball(P[tri[0]], P[tri[1]], P[tri[2]], center, radius)))
        continue;
      s.triangle_stamp[t] = epoch;
      s.ball.push_back(t);
      for (int32_t w : tri) {
        if (s.vertex_stamp[w] == epoch) continue;
        s.vertex_stamp[w] = epoch;
        const glm::dvec3 d = P[w] - center;
        if (exact || glm::dot(d, d) <= r2) s.queue.push_back(w);
      }
    }
  }
  if (s.ball.empty()) {
    out.skipped = true;
    out.skip = SkipReason::kIsolated;
    return out;
  }
  double area = 0;
  std::array<double, 6> T{};  // xx xy xz yy yz zz
  int interior_edges = 0;
  for (int32_t t : s.ball) {
    const auto& tri = mesh.triangles[t];
    area += exact ? detail::triangle_area_in_ball(P[tri[0]], P[tri[1]], P[tri[2]], center, radius)
                  : fd.area[t];
    for (int k = 0; k < 3; ++k) {
      const int32_t o = adj.triangle_neighbors[t][k];
      if (o < 0) {
        out.boundary = true;  // a boundary edge contributes nothing (beta = 0)
        continue;
      }
      if (fd.degenerate[o]) continue;
      if (s.triangle_stamp[o] == epoch && o < t) continue;  // each edge once
      ++interior_edges;
      const int32_t h = 3 * t + k;
      if (fd.beta[h] == 0) continue;
      const double len_in =
          exact ? detail::segment_length_in_ball(P[tri[k]], P[tri[(k + 1) % 3]], center, radius)
                : fd.edge_length[h];
      if (!(len_in > 0)) continue;
      const auto& m = fd.edge_tensor[h];
      for (int i = 0; i < 6; ++i) T[i] += len_in * m[i];
    }
  }
  if (interior_edges < 3) {
    out.skipped = true;
    out.skip = SkipReason::kSmallBall;
    return out;
  }
  if (!(area > 0)) {
    out.skipped = true;
    out.skip = SkipReason::kZeroArea;
    return out;
  }
  for (double& x : T) x /= area;
  out.tensor = {T[0], T[1], T[2], T[1], T[3], T[4], T[2], T[4], T[5]};
  for (double x : out.tensor)
    if (!std::isfinite(x)) {
      out.skipped = true;
      out.skip = SkipReason::kNonFinite;
    }
  return out;
}

}  // namespace

const char* skip_reason_name(SkipReason reason) {
  switch (reason) {
    case SkipReason::kIsolated:
      return "isolated vertex (no non-degenerate triangle)";
    case SkipReason::kSmallBall:
      return "ball too small (fewer than 3 interior edges)";
    case SkipReason::kZeroArea:
      return "ball of zero area";
    case SkipReason::kNonFinite:
      return "non-finite position or tensor";
  }
  return "unknown";
}

double mean_edge_length(const TriangleMesh& mesh, const MeshAdjacency& adj) {
  double sum = 0;
  int64_t count = 0;
  for (int32_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int32_t o = adj.triangle_neighbors[t][k];
      if (o >= 0 && o < t) continue;
      const double len = glm::length(mesh.positions[mesh.triangles[t][(k + 1) % 3]] -
                                     mesh.positions[mesh.triangles[t][k]]);
      if (!std::isfinite(len)) continue;
      sum += len;
      ++count;
    }
  }
  return count ? sum / count : 0;
}

CurvatureField compute_curvature(const TriangleMesh& mesh, const MeshAdjacency& adj,
                                 const CurvatureOptions& options, ThreadPool& pool) {
  const int32_t nv = mesh.vertex_count();
  GLINT_CHECK(static_cast<int64_t>(adj.vertex_triangle_offsets.size()) == int64_t{nv} + 1);
  GLINT_CHECK(adj.triangle_neighbors.size() == mesh.triangles.size());
  if (!std::isfinite(options.radius) || options.radius < 0)
    throw InputError(mesh.source, "curvature radius",
                     "must be a finite positive length (0 for the default)");
  if (!(options.default_radius_factor > 0) || !std::isfinite(options.default_radius_factor))
    throw InputError(mesh.source, "curvature radius factor", "must be finite and positive");

  CurvatureField field;
  field.mean_edge_length = mean_edge_length(mesh, adj);
  field.radius_used =
      options.radius > 0 ? options.radius : options.default_radius_factor * field.mean_edge_length;
  const FaceData fd = face_data(mesh, adj, options.unsigned_dihedral, pool);
  for (uint8_t d : fd.degenerate) field.degenerate_faces += d;
  for (size_t i = 0; i < fd.inconsistent.size(); ++i) {
    const int32_t o = adj.triangle_neighbors[i / 3][i % 3];
    if (fd.inconsistent[i] && static_cast<int32_t>(i / 3) < o) ++field.inconsistent_edges;
  }
  const std::vector<glm::dvec3> vnormal = vertex_normals(mesh, adj, fd);

  field.normal.resize(nv);
  field.e_max.resize(nv);
  field.e_min.resize(nv);
  field.kappa_max.resize(nv);
  field.kappa_min.resize(nv);
  field.anisotropy_weight.resize(nv);
  std::vector<uint8_t> skip(nv, 0), boundary(nv, 0);

  FrameOptions frame_options;
  frame_options.fallback_reference = options.fallback_reference;
  frame_options.umbilic_low = options.umbilic_low;
  frame_options.umbilic_high = options.umbilic_high;
  frame_options.flat_scale = options.flat_scale;
  frame_options.radius = field.radius_used > 0 ? field.radius_used : 1;
  const double radius = field.radius_used;

  // Chunks depend on #V only (at most 32 of them, so the per-chunk scratch of #V + #F stamps
  // is cheap); each vertex writes only its own outputs: bit-identical for any thread count.
  const int64_t grain = std::max<int64_t>(1024, (int64_t{nv} + 31) / 32);
  parallel_for(pool, nv, grain, [&](int64_t begin, int64_t end) {
    Scratch s;
    s.vertex_stamp.assign(nv, 0);
    s.triangle_stamp.assign(mesh.triangles.size(), 0);
    for (int64_t v = begin; v < end; ++v) {
      const VertexResult r =
          vertex_tensor(mesh, adj, fd, static_cast<int32_t>(v), radius, options.exact_ball, s);
      const std::array<double, 9> zero{};
      const PrincipalFrame f =
          principal_frame(r.skipped ? zero : r.tensor, vnormal[v], frame_options);
      field.normal[v] = f.normal;
      field.e_max[v] = f.e_max;
      field.e_min[v] = f.e_min;
      field.kappa_max[v] = f.kappa_max;
      field.kappa_min[v] = f.kappa_min;
      field.anisotropy_weight[v] = f.anisotropy_weight;
      skip[v] = r.skipped ? static_cast<uint8_t>(r.skip) : 0;
      boundary[v] = r.boundary;
    }
  });
  for (int32_t v = 0; v < nv; ++v) {
    field.boundary_vertices += boundary[v];
    if (!skip[v]) continue;
    field.skipped.push_back(v);
    field.skip_reasons.push_back(static_cast<SkipReason>(skip[v]));
  }
  return field;
}

}  // namespace glint
