#include "glint/curvature/curvature_tensor.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>

#include <glm/geometric.hpp>

#include "ball_geometry.h"
#include "curvature_walk.h"
#include "glint/core/error.h"
#include "glint/core/finite.h"
#include "glint/core/scratch_pool.h"
#include "glint/curvature/principal_frame.h"
#include "glint/mesh/vertex_normals.h"

namespace glint::curvature {
namespace {

// Per-face data computed once: unit normal, area, and whether the face is degenerate (zero
// area relative to its size, a repeated index, or a non-finite corner).
struct FaceData {
  std::vector<glm::dvec3> normal;  // empty unless face_data(half_edges = true)
  std::vector<double> area;
  std::vector<uint8_t> degenerate;
  // The exact ball's per half-edge data (empty for the paper ball, which keeps its own in
  // PaperBallMesh). Per half-edge (3 t + k): signed dihedral angle, 0 on boundary/degenerate
  // edges.
  std::vector<double> beta;
  // Per half-edge: 1 when the face across has the same orientation of this edge.
  std::vector<uint8_t> inconsistent;
  // Per half-edge: beta * ê êᵀ (xx xy xz yy yz zz) and |e|, so that the per-vertex loop is six
  // multiply-adds per edge (both half-edges of an edge hold the same values).
  std::vector<std::array<double, 6>> edge_tensor;
  std::vector<double> edge_length;
};

// The dihedral angle at half-edge k of t, with o the face across (both non-degenerate), as
// the two arguments of atan2 and the sign: beta = atan2(x, y), negated when `negative`.
struct Dihedral {
  double x, y;
  bool negative;
  bool same;  // o runs the edge the same way as t: inconsistently oriented
};

// nt, no: the unit normals of t and o (FaceData::normal, face_normal).
Dihedral dihedral(const mesh::TriangleMesh& mesh, const glm::dvec3& nt, const glm::dvec3& no,
                  int64_t t, int k, int32_t o, bool unsigned_dihedral) {
  const auto& P = mesh.positions;
  const int32_t va = mesh.triangles[t][k], vb = mesh.triangles[t][(k + 1) % 3];
  // Orientation: a consistent neighbour runs the edge vb -> va.
  bool same = false;
  for (int j = 0; j < 3; ++j)
    if (mesh.triangles[o][j] == va && mesh.triangles[o][(j + 1) % 3] == vb) same = true;
  const glm::dvec3 n1 = nt;
  const glm::dvec3 n2 = same ? -no : no;  // as if oriented like t
  const glm::dvec3 cr = glm::cross(n1, n2);
  // atan2 keeps full precision near 0, where acos(n1 . n2) loses half the digits.
  // Convex (outward normals turning away from each other across the edge) when
  // (n1 x n2) points along the edge as it runs in t.
  return {glm::length(cr), glm::dot(n1, n2), !unsigned_dihedral && glm::dot(cr, P[vb] - P[va]) < 0,
          same};
}

double beta_of(const Dihedral& d) {
  const double beta = std::atan2(d.x, d.y);
  return d.negative ? -beta : beta;
}

// The edge's unit vector, the same from either side: oriented from the lower vertex index.
// False (and no unit vector) when the edge has no positive length.
bool edge_unit(const mesh::TriangleMesh& mesh, int32_t va, int32_t vb, double* len, glm::dvec3* u) {
  const auto& P = mesh.positions;
  const glm::dvec3 e = va < vb ? P[vb] - P[va] : P[va] - P[vb];
  *len = glm::length(e);
  if (!(*len > 0)) return false;
  *u = e / *len;
  return true;
}

std::array<double, 6> edge_tensor(double beta, const glm::dvec3& u) {
  return {beta * u.x * u.x, beta * u.x * u.y, beta * u.x * u.z,
          beta * u.y * u.y, beta * u.y * u.z, beta * u.z * u.z};
}

// The unit normal of a non-degenerate face, computed as face_data computes it (bit for bit).
glm::dvec3 face_normal(const mesh::TriangleMesh& mesh, int64_t t) {
  const auto& P = mesh.positions;
  const auto& tri = mesh.triangles[t];
  const glm::dvec3 &a = P[tri[0]], &b = P[tri[1]], &c = P[tri[2]];
  const glm::dvec3 cr = glm::cross(b - a, c - a);
  return cr / glm::length(cr);
}

// half_edges: also the normals and the per half-edge data (the general walk's); without them
// the normals are left empty (face_normal recomputes one where needed: cheaper than the pages).
FaceData face_data(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                   bool unsigned_dihedral, bool half_edges, ThreadPool& pool) {
  const int64_t nf = mesh.triangle_count();
  FaceData fd;
  if (half_edges) fd.normal.assign(nf, glm::dvec3(0));
  fd.area.assign(nf, 0);
  fd.degenerate.assign(nf, 0);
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
        if (half_edges) fd.normal[t] = cr / len;
        fd.area[t] = 0.5 * len;
      }
    }
  });
  if (!half_edges) return fd;
  fd.beta.assign(3 * nf, 0);
  fd.inconsistent.assign(3 * nf, 0);
  fd.edge_tensor.assign(3 * nf, {});
  fd.edge_length.assign(3 * nf, 0);
  const auto& nb = adj.triangle_neighbors;
  parallel_for(pool, nf, 4096, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t) {
      for (int k = 0; k < 3; ++k) {
        const int32_t o = nb[t][k];
        if (o < 0 || fd.degenerate[t] || fd.degenerate[o]) continue;
        const Dihedral d = dihedral(mesh, fd.normal[t], fd.normal[o], t, k, o, unsigned_dihedral);
        fd.inconsistent[3 * t + k] = d.same;
        const double beta = beta_of(d);
        fd.beta[3 * t + k] = beta;
        double len;
        glm::dvec3 u;
        const bool has_unit =
            edge_unit(mesh, mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3], &len, &u);
        fd.edge_length[3 * t + k] = len;
        if (has_unit) fd.edge_tensor[3 * t + k] = edge_tensor(beta, u);
      }
    }
  });
  return fd;
}

// The mesh's own normals when it has usable ones (then `out` stays empty: no copy), else
// the angle-weighted normals of mesh/vertex_normals.h (the one routine: loaded and
// procedural meshes come with normals, so only a mesh built by hand gets here).
const std::vector<glm::dvec3>& vertex_normals(const mesh::TriangleMesh& mesh,
                                              std::vector<glm::dvec3>& out) {
  if (mesh.normals.size() == mesh.positions.size()) {
    bool ok = true;
    for (const auto& n : mesh.normals) ok = ok && all_finite(n) && glm::dot(n, n) > 0.25;
    if (ok) return mesh.normals;
  }
  out = mesh::angle_weighted_normals(mesh);
  return out;
}

// The paper's ball's edges, laid out for the per-vertex accumulation (computed once per mesh;
// the walk itself runs over the adjacency and FaceData). Memory is what costs here (a
// fresh page is slower to fault in than the arithmetic done on it), so it is kept small:
//  - slot: per half-edge (3 t + k), the edge's entry in `weighted`, ~entry where this side
//    adds it negated, kNoEdge where the face across is degenerate (or there is none).
//  - weighted: one per interior edge, |e| * beta ê êᵀ as the face of lower index sees it (zero
//    where the edge adds nothing: beta = 0 or |e| = 0). Adding +-0 to a sum that starts at +0
//    never changes its bits, so the sums are those of the per-half-edge loop, term for term.
//    Both sides of an edge compute the same atan2 arguments bit for bit (the cross product
//    and dot product of the two normals only change sign or operand order); the sign of beta
//    may differ between the sides (inconsistently oriented faces), hence ~entry.
struct PaperBallMesh {
  static constexpr int32_t kNoEdge = std::numeric_limits<int32_t>::min();
  // Left uninitialised when allocated (every entry is written once): a fresh page is paid for
  // when first touched, and touching it once is cheaper than zeroing it and then writing it.
  std::unique_ptr<std::array<int32_t, 3>[]> slot;  // #F
  std::unique_ptr<std::array<double, 6>[]> weighted;
  int64_t inconsistent_edges = 0;
  // False if some edge's two sides disagreed on the atan2 arguments after all; the caller
  // then uses the general walk (never seen: IEEE arithmetic makes them agree).
  bool ok = true;
};

PaperBallMesh paper_ball_mesh(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                              const FaceData& fd, bool unsigned_dihedral, ThreadPool& pool) {
  PaperBallMesh pb;
  const int64_t nf = mesh.triangle_count();
  const auto& nb = adj.triangle_neighbors;
  // An interior edge is owned by its face of lower index, which fills in both half-edges'
  // slots; entries in the owners' order (chunk by chunk, each chunk's count first).
  auto owns = [&](int64_t t, int k) {
    const int32_t o = nb[t][k];
    return o > t && !fd.degenerate[t] && !fd.degenerate[o];
  };
  const int64_t grain = 4096, chunks = (nf + grain - 1) / grain;
  std::vector<int64_t> chunk_first(chunks + 1, 0);
  parallel_for(pool, nf, grain, [&](int64_t begin, int64_t end) {
    int64_t n = 0;
    for (int64_t t = begin; t < end; ++t) n += owns(t, 0) + owns(t, 1) + owns(t, 2);
    chunk_first[begin / grain + 1] = n;
  });
  for (int64_t c = 0; c < chunks; ++c) chunk_first[c + 1] += chunk_first[c];
  GLINT_CHECK(chunk_first[chunks] < std::numeric_limits<int32_t>::max());
  pb.slot.reset(new std::array<int32_t, 3>[std::max<int64_t>(nf, 1)]);
  pb.weighted.reset(new std::array<double, 6>[std::max<int64_t>(chunk_first[chunks], 1)]);
  std::vector<uint8_t> chunk_failed(chunks, 0);
  std::vector<int64_t> chunk_inconsistent(chunks, 0);
  parallel_for(pool, nf, grain, [&](int64_t begin, int64_t end) {
    const int64_t c = begin / grain;
    int32_t next = static_cast<int32_t>(chunk_first[c]);
    for (int64_t t = begin; t < end; ++t) {
      const glm::dvec3 nt = fd.degenerate[t] ? glm::dvec3(0) : face_normal(mesh, t);
      for (int k = 0; k < 3; ++k) {
        const int32_t o = nb[t][k];
        if (o < 0 || fd.degenerate[t] || fd.degenerate[o]) {
          pb.slot[t][k] = PaperBallMesh::kNoEdge;
          continue;
        }
        if (o < t) continue;  // filled in by its owner, o
        const int32_t slot = next++;
        const glm::dvec3 no = face_normal(mesh, o);
        const Dihedral d = dihedral(mesh, nt, no, t, k, o, unsigned_dihedral);
        chunk_inconsistent[c] += d.same;
        const double beta = beta_of(d);
        double len;
        glm::dvec3 u;
        std::array<double, 6> w{};
        if (beta != 0 &&
            edge_unit(mesh, mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3], &len, &u)) {
          const std::array<double, 6> m = edge_tensor(beta, u);
          for (int i = 0; i < 6; ++i) w[i] = len * m[i];
        }
        pb.weighted[slot] = w;
        pb.slot[t][k] = slot;
        // The other side: the half-edge of o with the same two vertices. Its atan2 arguments
        // must be these bit for bit (checked); its beta is then +-this one.
        const int32_t va = mesh.triangles[t][k], vb = mesh.triangles[t][(k + 1) % 3];
        int j = -1;
        for (int i = 0; i < 3; ++i) {
          const int32_t a = mesh.triangles[o][i], b = mesh.triangles[o][(i + 1) % 3];
          if (nb[o][i] == t && ((a == va && b == vb) || (a == vb && b == va))) j = i;
        }
        if (j < 0) {
          chunk_failed[c] = 1;
          continue;
        }
        const Dihedral od =
            dihedral(mesh, no, nt, o, j, static_cast<int32_t>(t), unsigned_dihedral);
        if (std::bit_cast<uint64_t>(od.x) != std::bit_cast<uint64_t>(d.x) ||
            std::bit_cast<uint64_t>(od.y) != std::bit_cast<uint64_t>(d.y))
          chunk_failed[c] = 1;
        pb.slot[o][j] = od.negative == d.negative ? slot : ~slot;
      }
    }
  });
  for (uint8_t f : chunk_failed) pb.ok = pb.ok && !f;
  for (int64_t n : chunk_inconsistent) pb.inconsistent_edges += n;
  return pb;
}

// The balanced ball's triangles (CurvatureOptions::Ball::kBalanced), one record of 64 bytes
// each, so that a ball is one sum over its triangles with no per-edge work left:
//  - m: half of the sum of the triangle's three edge terms |e| * beta ê êᵀ (xx xy xz yy yz zz),
//    each as this face sees the edge (the sign of beta from its own orientation; a boundary
//    edge, or one whose face across is degenerate, adds nothing). An edge inside B is then
//    counted whole (half from each face), an edge on B's rim half.
//  - area: the triangle's area (0 when degenerate, and then it never joins a ball).
//  - half_edges: how many of its edges have a non-degenerate face across.
//  - boundary: 1 when one of its edges has no face across.
// Each face computes its own edges: the two sides of an edge compute the same atan2 arguments
// bit for bit (PaperBallMesh checks it), so m is what a shared per-edge value would give.
struct alignas(64) BalancedTriangle {
  double m[6];
  double area;
  int32_t half_edges;
  int32_t boundary;
};

struct BalancedBallMesh {
  // Left uninitialised when allocated (every record is written once), as PaperBallMesh's.
  std::unique_ptr<BalancedTriangle[]> triangle;  // #F
  int64_t inconsistent_edges = 0;
};

BalancedBallMesh balanced_ball_mesh(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                                    const FaceData& fd, bool unsigned_dihedral, ThreadPool& pool) {
  BalancedBallMesh bb;
  const int64_t nf = mesh.triangle_count();
  const auto& nb = adj.triangle_neighbors;
  bb.triangle.reset(new BalancedTriangle[std::max<int64_t>(nf, 1)]);
  const int64_t grain = 4096, chunks = (nf + grain - 1) / grain;
  std::vector<int64_t> chunk_inconsistent(std::max<int64_t>(chunks, 0), 0);
  parallel_for(pool, nf, grain, [&](int64_t begin, int64_t end) {
    int64_t inconsistent = 0;
    for (int64_t t = begin; t < end; ++t) {
      BalancedTriangle& b = bb.triangle[t];
      double sum[6] = {0, 0, 0, 0, 0, 0};
      b.half_edges = 0;
      b.boundary = 0;
      b.area = fd.area[t];
      const glm::dvec3 nt = fd.degenerate[t] ? glm::dvec3(0) : face_normal(mesh, t);
      for (int k = 0; k < 3; ++k) {
        const int32_t o = nb[t][k];
        if (o < 0) {
          b.boundary = 1;
          continue;
        }
        if (fd.degenerate[t] || fd.degenerate[o]) continue;
        ++b.half_edges;
        const Dihedral d = dihedral(mesh, nt, face_normal(mesh, o), t, k, o, unsigned_dihedral);
        inconsistent += d.same && o > t;
        const double beta = beta_of(d);
        double len;
        glm::dvec3 u;
        if (beta == 0 ||
            !edge_unit(mesh, mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3], &len, &u))
          continue;
        const std::array<double, 6> e = edge_tensor(beta, u);
        for (int i = 0; i < 6; ++i) sum[i] += len * e[i];
      }
      // Halving is exact (a power of two), so m is the sum of the halved terms bit for bit.
      for (int i = 0; i < 6; ++i) b.m[i] = 0.5 * sum[i];
    }
    chunk_inconsistent[begin / grain] = inconsistent;
  });
  for (int64_t n : chunk_inconsistent) bb.inconsistent_edges += n;
  return bb;
}

// Scratch for a run of vertices: stamps instead of clearing per vertex.
struct Scratch {
  std::vector<int32_t> vertex_stamp, triangle_stamp;
  std::vector<int32_t> queue, ball;
  // walk_paper_ball's queue (#V entries) and the paper ball's member list (#F), left
  // uninitialised (only the first few hundred are ever touched).
  std::unique_ptr<int32_t[]> paper_queue, paper_ball;
  int32_t epoch = 0;
};

// A new Scratch: stamps for every vertex and triangle, and the buffers of the paper ball's walk
// (walk: the paper and balanced balls) and of its member list (members: the paper ball's). One
// per worker (core/scratch_pool.h): its contents never reach a result, the stamps only have to
// be unique per Scratch.
std::unique_ptr<Scratch> make_scratch(int32_t vertices, int32_t triangles, bool walk,
                                      bool members) {
  auto s = std::make_unique<Scratch>();
  s->vertex_stamp.assign(vertices, 0);
  s->triangle_stamp.assign(triangles, 0);
  if (walk) s->paper_queue.reset(new int32_t[std::max(vertices, 1)]);
  if (members) s->paper_ball.reset(new int32_t[std::max(triangles, 1)]);
  return s;
}

struct VertexResult {
  std::array<double, 9> tensor{};
  SkipReason skip{};
  bool skipped = false, boundary = false;
};

// The tensor from the ball's sums T (xx xy xz yy yz zz), or the reason it has none
// (small_ball: fewer than 3 interior edges).
void finish_tensor(bool small_ball, double area, std::array<double, 6> T, VertexResult& out) {
  if (small_ball) {
    out.skipped = true;
    out.skip = SkipReason::kSmallBall;
    return;
  }
  if (!(area > 0)) {
    out.skipped = true;
    out.skip = SkipReason::kZeroArea;
    return;
  }
  for (double& x : T) x /= area;
  out.tensor = {T[0], T[1], T[2], T[1], T[3], T[4], T[2], T[4], T[5]};
  for (double x : out.tensor)
    if (!std::isfinite(x)) {
      out.skipped = true;
      out.skip = SkipReason::kNonFinite;
    }
}

VertexResult vertex_tensor(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                           const FaceData& fd, int32_t v, double radius, bool exact, Scratch& s) {
  VertexResult out;
  const auto& P = mesh.positions;
  const glm::dvec3 center = P[v];
  if (!all_finite(center)) {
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
  // reached vertex joins B (docs/method.md §1), so the walk never jumps to another sheet.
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
  finish_tensor(interior_edges < 3, area, T, out);
  return out;
}

// The paper ball's walk, which the balanced ball shares: from v, over the vertices within
// radius of it. Every queued vertex is inside, so each of its non-degenerate triangles joins B
// (in the adjacency's order); their corners are tested once per ball (the stamp), in each
// triangle's corner order, and queued when inside. join(t) is called for each member as it
// joins. Returns the number of members, or -1 (and joins none) when v's position is not
// finite.
template <class Join>
int32_t walk_paper_ball(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                        const FaceData& fd, int32_t v, double radius, Scratch& s, Join&& join) {
  const glm::dvec3* P = mesh.positions.data();
  const glm::dvec3 center = P[v];
  if (!all_finite(center)) return -1;
  const int32_t epoch = ++s.epoch;
  const double r2 = radius * radius;
  int32_t* vstamp = s.vertex_stamp.data();
  int32_t* tstamp = s.triangle_stamp.data();
  // The queue holds each vertex at most once, so #V entries never overflow.
  int32_t* queue = s.paper_queue.get();
  int32_t queued = 0, balled = 0;
  queue[queued++] = v;
  vstamp[v] = epoch;
  const int32_t* offsets = adj.vertex_triangle_offsets.data();
  const int32_t* incident = adj.vertex_triangles.data();
  const uint8_t* degenerate = fd.degenerate.data();
  const std::array<int32_t, 3>* tris = mesh.triangles.data();
  for (int32_t qi = 0; qi < queued; ++qi) {
    const int32_t u = queue[qi];
    const int32_t fan_end = offsets[u + 1];
    for (int32_t i = offsets[u]; i < fan_end; ++i) {
      const int32_t t = incident[i];
      if (tstamp[t] == epoch || degenerate[t]) continue;
      tstamp[t] = epoch;
      ++balled;
      join(t);
      const std::array<int32_t, 3> tri = tris[t];
      for (int j = 0; j < 3; ++j) {
        const int32_t w = tri[j];
        if (vstamp[w] == epoch) continue;
        vstamp[w] = epoch;
        const glm::dvec3 d = P[w] - center;
        if (glm::dot(d, d) <= r2) queue[queued++] = w;
      }
    }
  }
  return balled;
}

// The outcome of a walk that found nothing to sum: false (and out set) when it did.
bool walked(int32_t balled, VertexResult& out) {
  if (balled > 0) return true;
  out.skipped = true;
  out.skip = balled < 0 ? SkipReason::kNonFinite : SkipReason::kIsolated;
  return false;
}

// vertex_tensor for the paper's ball (exact = false) with PaperBallMesh's edges: the same
// walk, the same sums in the same order, bit for bit.
VertexResult paper_ball_tensor(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                               const FaceData& fd, const PaperBallMesh& pb, int32_t v,
                               double radius, Scratch& s) {
  VertexResult out;
  // The ball each triangle at most once: #F entries never overflow.
  int32_t* ball = s.paper_ball.get();
  const int32_t balled = walk_paper_ball(mesh, adj, fd, v, radius, s,
                                         [ball, n = 0](int32_t t) mutable { ball[n++] = t; });
  if (!walked(balled, out)) return out;
  const int32_t epoch = s.epoch;
  const int32_t* tstamp = s.triangle_stamp.data();
  // Three pairs of lanes; lane-wise IEEE adds, the same as six scalar sums.
  typedef double Pair __attribute__((vector_size(16), aligned(8)));
  bool boundary = false;
  Pair T01 = {0, 0}, T23 = {0, 0}, T45 = {0, 0};  // xx xy | xz yy | yz zz
  double area = 0;
  int interior_edges = 0;
  const std::array<int32_t, 3>* across = adj.triangle_neighbors.data();
  const std::array<int32_t, 3>* slots = pb.slot.get();
  const std::array<double, 6>* weighted = pb.weighted.get();
  const double* areas = fd.area.data();
  for (int32_t bi = 0; bi < balled; ++bi) {
    const int32_t t = ball[bi];
    area += areas[t];
    const std::array<int32_t, 3> nb = across[t], sl = slots[t];
    auto edge = [&](int k) {
      const int32_t o = nb[k];
      if (o < 0) {
        boundary = true;  // a boundary edge contributes nothing (beta = 0)
        return;
      }
      const int32_t slot = sl[k];
      if (slot == PaperBallMesh::kNoEdge) return;  // the face across is degenerate
      if (o < t && tstamp[o] == epoch) return;     // each edge once
      ++interior_edges;
      const double* m = weighted[slot < 0 ? ~slot : slot].data();
      Pair w01 = *reinterpret_cast<const Pair*>(m), w23 = *reinterpret_cast<const Pair*>(m + 2),
           w45 = *reinterpret_cast<const Pair*>(m + 4);
      if (slot < 0) {
        w01 = -w01;
        w23 = -w23;
        w45 = -w45;
      }
      T01 += w01;
      T23 += w23;
      T45 += w45;
    };
    edge(0);
    edge(1);
    edge(2);
  }
  out.boundary = boundary;
  finish_tensor(interior_edges < 3, area, {T01[0], T01[1], T23[0], T23[1], T45[0], T45[1]}, out);
  return out;
}

// The balanced ball's tensor: the paper ball's walk (the same triangles in the same order),
// summing each member's BalancedTriangle as it joins.
VertexResult balanced_ball_tensor(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                                  const FaceData& fd, const BalancedBallMesh& bb, int32_t v,
                                  double radius, Scratch& s) {
  VertexResult out;
  const BalancedTriangle* records = bb.triangle.get();
  // Lane-wise IEEE adds, the same as scalar sums.
  typedef double Pair __attribute__((vector_size(16)));
  Pair T01 = {0, 0}, T23 = {0, 0}, T45 = {0, 0};  // xx xy | xz yy | yz zz
  double area = 0;
  int64_t half_edges = 0;
  int32_t boundary = 0;
  const int32_t balled = walk_paper_ball(mesh, adj, fd, v, radius, s, [&](int32_t t) {
    const BalancedTriangle& b = records[t];
    T01 += *reinterpret_cast<const Pair*>(b.m);
    T23 += *reinterpret_cast<const Pair*>(b.m + 2);
    T45 += *reinterpret_cast<const Pair*>(b.m + 4);
    area += b.area;
    half_edges += b.half_edges;
    boundary |= b.boundary;
  });
  if (!walked(balled, out)) return out;
  out.boundary = boundary != 0;
  // An edge inside B has two member sides, a rim edge one: the half-edges are twice the edges'
  // weight (inside 1, rim 1/2). Fewer than 3 is a ball of less than one and a half edges.
  finish_tensor(half_edges < 3, area, {T01[0], T01[1], T23[0], T23[1], T45[0], T45[1]}, out);
  return out;
}

}  // namespace

const char* ball_name(Ball ball) {
  switch (ball) {
    case Ball::kPaper:
      return "paper";
    case Ball::kExact:
      return "exact";
    case Ball::kBalanced:
      return "balanced";
  }
  return "unknown";
}

bool parse_ball(const std::string& name, Ball* ball) {
  for (Ball b : {Ball::kPaper, Ball::kExact, Ball::kBalanced})
    if (name == ball_name(b)) {
      if (ball) *ball = b;
      return true;
    }
  return false;
}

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

double mesh_mean_edge_length(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj) {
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

namespace {

CurvatureField compute(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                       const CurvatureOptions& options, ThreadPool& pool, bool compact_walk) {
  const int32_t nv = mesh.vertex_count();
  GLINT_CHECK(static_cast<int64_t>(adj.vertex_triangle_offsets.size()) == int64_t{nv} + 1);
  GLINT_CHECK(adj.triangle_neighbors.size() == mesh.triangles.size());
  if (!std::isfinite(options.radius) || options.radius < 0)
    throw InputError(mesh.source, "curvature radius",
                     "must be a finite positive length (0 for the default)");
  if (!(options.default_radius_factor > 0) || !std::isfinite(options.default_radius_factor))
    throw InputError(mesh.source, "curvature radius factor", "must be finite and positive");

  CurvatureField field;
  field.mean_edge_length = mesh_mean_edge_length(mesh, adj);
  field.radius_used =
      options.radius > 0 ? options.radius : options.default_radius_factor * field.mean_edge_length;
  // The paper ball keeps its edges in PaperBallMesh, the balanced ball its triangles in
  // BalancedBallMesh; the exact ball (and the paper ball's reference, or should the compact
  // layout ever refuse a mesh) walks FaceData's half-edges.
  const bool balanced = options.ball == Ball::kBalanced;
  const bool exact = options.ball == Ball::kExact;
  bool paper = options.ball == Ball::kPaper && compact_walk;
  FaceData fd = face_data(mesh, adj, options.unsigned_dihedral, !paper && !balanced, pool);
  BalancedBallMesh bb;
  if (balanced) bb = balanced_ball_mesh(mesh, adj, fd, options.unsigned_dihedral, pool);
  PaperBallMesh pb;
  if (paper) {
    pb = paper_ball_mesh(mesh, adj, fd, options.unsigned_dihedral, pool);
    if (!pb.ok) {
      paper = false;
      pb = PaperBallMesh{};
      fd = face_data(mesh, adj, options.unsigned_dihedral, true, pool);
    }
  }
  for (uint8_t d : fd.degenerate) field.degenerate_faces += d;
  if (paper) field.inconsistent_edges = pb.inconsistent_edges;
  if (balanced) field.inconsistent_edges = bb.inconsistent_edges;
  for (size_t i = 0; i < fd.inconsistent.size(); ++i) {
    const int32_t o = adj.triangle_neighbors[i / 3][i % 3];
    if (fd.inconsistent[i] && static_cast<int32_t>(i / 3) < o) ++field.inconsistent_edges;
  }
  std::vector<glm::dvec3> computed_normals;
  const std::vector<glm::dvec3>& vnormal = vertex_normals(mesh, computed_normals);

  // The outputs are fresh memory: zero-filled side by side on the pool's threads (first
  // touching new pages is a good part of the run time).
  std::vector<uint8_t> skip, boundary;
  std::vector<glm::dvec3>* const vectors[] = {&field.normal, &field.e_max, &field.e_min};
  std::vector<double>* const scalars[] = {&field.kappa_max, &field.kappa_min,
                                          &field.anisotropy_weight};
  parallel_for(pool, 6, 1, [&](int64_t i, int64_t) {
    if (i < 3) vectors[i]->resize(nv);
    if (i >= 3) scalars[i - 3]->resize(nv);
    if (i == 5) {
      skip.assign(nv, 0);
      boundary.assign(nv, 0);
    }
  });

  FrameOptions frame_options;
  frame_options.solver = options.solver;
  frame_options.fallback_reference = options.fallback_reference;
  frame_options.umbilic_low = options.umbilic_low;
  frame_options.umbilic_high = options.umbilic_high;
  frame_options.flat_scale = options.flat_scale;
  frame_options.radius = field.radius_used > 0 ? field.radius_used : 1;
  const double radius = field.radius_used;

  // Chunks depend on #V only (at most 32 of them); each vertex writes only its own outputs:
  // bit-identical for any thread count. The #V + #F stamps are allocated once per worker.
  ScratchPool<Scratch> scratch_pool;
  const int32_t nt = mesh.triangle_count();
  const int64_t grain = std::max<int64_t>(1024, (int64_t{nv} + 31) / 32);
  parallel_for(pool, nv, grain, [&](int64_t begin, int64_t end) {
    std::unique_ptr<Scratch> scratch =
        scratch_pool.take([&] { return make_scratch(nv, nt, paper || balanced, paper); });
    Scratch& s = *scratch;
    for (int64_t v = begin; v < end; ++v) {
      const int32_t vi = static_cast<int32_t>(v);
      const VertexResult r = balanced ? balanced_ball_tensor(mesh, adj, fd, bb, vi, radius, s)
                             : paper  ? paper_ball_tensor(mesh, adj, fd, pb, vi, radius, s)
                                      : vertex_tensor(mesh, adj, fd, vi, radius, exact, s);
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
    scratch_pool.give_back(std::move(scratch));
  });
  for (int32_t v = 0; v < nv; ++v) {
    field.boundary_vertices += boundary[v];
    if (!skip[v]) continue;
    field.skipped.push_back(v);
    field.skip_reasons.push_back(static_cast<SkipReason>(skip[v]));
  }
  return field;
}

}  // namespace

CurvatureField compute_curvature(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                                 const CurvatureOptions& options, ThreadPool& pool) {
  return compute(mesh, adj, options, pool, true);
}

CurvatureField detail::compute_curvature_general_walk(const mesh::TriangleMesh& mesh,
                                                      const mesh::MeshAdjacency& adj,
                                                      const CurvatureOptions& options,
                                                      ThreadPool& pool) {
  return compute(mesh, adj, options, pool, false);
}

}  // namespace glint::curvature
