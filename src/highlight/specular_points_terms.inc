// The specular-point search's lane kernels, written once for every lane width: the per-vertex
// terms (specular_points.cpp's vertex_terms), a vertex a lane, and the residual bound's cull,
// a triangle a lane. Included into a namespace that defines V (kLanes doubles), kLanes and the
// lane operations set1, add, sub, mul, div, sqrt_lanes, greater (a > b, false on NaN), equal
// (a == b, false on NaN), and_lanes, or_lanes, andnot (~a & b), min_lanes and max_lanes (as
// minpd and maxpd), movemask, gather(p, component) (component 0, 1, 2 of p[0 .. kLanes)),
// store_terms (kLanes vertices' D, |D|^2 and H into their VertexTerms, transposed in
// registers: through a stack array it was seven vector stores and 28 scalar copies) and
// gather_terms (a corner's D and |D|^2 of kLanes triangles, each vertex's four in one load
// from the terms and transposed; not through a stack array, which would stall on store
// forwarding: the cull was 1.6 times slower so).
// Each lane does the scalar code's IEEE operations in its order (glm::dot is (x x + y y) + z z,
// glm's length the square root of it, a vector over a scalar three divisions; no FMA), so
// every width gives the same bits; a lane's branches are selects.

struct Lanes3 {
  V x, y, z;
};

inline V select(V mask, V a, V b) { return or_lanes(and_lanes(mask, a), andnot(mask, b)); }

inline Lanes3 broadcast(const glm::dvec3& a) { return {set1(a.x), set1(a.y), set1(a.z)}; }

inline Lanes3 load(const glm::dvec3* a) { return {gather(a, 0), gather(a, 1), gather(a, 2)}; }

inline V dot(const Lanes3& a, const Lanes3& b) {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}

// v / |v| where |v| > min_length, else zero.
inline Lanes3 normalized_or_zero(const Lanes3& v, V min_length) {
  const V len = sqrt_lanes(dot(v, v)), ok = greater(len, min_length), zero = set1(0.0);
  return {select(ok, div(v.x, len), zero), select(ok, div(v.y, len), zero),
          select(ok, div(v.z, len), zero)};
}

// Lanes where all three components are zero (v == dvec3(0.0): -0 counts as zero).
inline V is_zero(const Lanes3& v) {
  const V zero = set1(0.0);
  return and_lanes(and_lanes(equal(v.x, zero), equal(v.y, zero)), equal(v.z, zero));
}

// normalize(p - x), zero when p = x (to_light for a point light, to_eye for a perspective eye).
inline Lanes3 towards(const Lanes3& p, const Lanes3& x) {
  return normalized_or_zero({sub(p.x, x.x), sub(p.y, x.y), sub(p.z, x.z)}, set1(0.0));
}

// The terms of vertices [begin, begin + kLanes k) for the largest k that fits in [begin, end);
// returns the first vertex left to the caller. l0, v0: a directional light's L and an
// orthographic eye's V (fixed_l, fixed_v), normalised once.
int64_t vertex_terms(const mesh::TriangleMesh& mesh, const ObjectLight& light, const ObjectEye& eye,
                     bool fixed_l, bool fixed_v, const glm::dvec3& l0, const glm::dvec3& v0,
                     int64_t begin, int64_t end, VertexTerms* out) {
  const V zero = set1(0.0), tiny = set1(1e-9);
  const Lanes3 light_at = broadcast(light.position), eye_at = broadcast(eye.position);
  const Lanes3 fixed_l_lanes = broadcast(l0), fixed_v_lanes = broadcast(v0);
  int64_t i = begin;
  for (; i + kLanes <= end; i += kLanes) {
    const Lanes3 x = load(&mesh.positions[size_t(i)]);
    const Lanes3 l = fixed_l ? fixed_l_lanes : towards(light_at, x);
    const Lanes3 v = fixed_v ? fixed_v_lanes : towards(eye_at, x);
    // halfway_from: zero where L or V is zero, else normalize(L + V) when |L + V| > 1e-9.
    const V undefined = or_lanes(is_zero(l), is_zero(v));
    Lanes3 h = normalized_or_zero({add(l.x, v.x), add(l.y, v.y), add(l.z, v.z)}, tiny);
    h = {select(undefined, zero, h.x), select(undefined, zero, h.y), select(undefined, zero, h.z)};
    const Lanes3 n = load(&mesh.normals[size_t(i)]);
    const V none = is_zero(h);  // terms_from's H == 0: D zero, |D|^2 = -1
    const Lanes3 d{select(none, zero, sub(n.x, h.x)), select(none, zero, sub(n.y, h.y)),
                   select(none, zero, sub(n.z, h.z))};
    const V dd = select(none, set1(-1.0), dot(d, d));
    store_terms(out + i, d.x, d.y, d.z, dd, h.x, h.y, h.z);
  }
  return i;
}

// residual_exceeds_everywhere for the kLanes triangles tris[0 .. kLanes) at once, a triangle a
// lane, and false where a vertex's H is undefined (solve_triangle's kDegenerate, left to it):
// bit k set when triangle k is culled. Each lane does the scalar test's IEEE operations in its
// order, and min_lanes and max_lanes pick what std::min and std::max over {c0, c1, c2} pick
// (min_lanes(x, m) is x < m ? x : m, max_lanes(x, m) x > m ? x : m), so the outcome is the
// scalar test's. Most of a mesh's triangles end here.
int culled_lanes(const VertexTerms* terms, const std::array<int32_t, 3>* tris,
                 const SpecularPointOptions& options) {
  const V zero = set1(0.0);
  V dx[3], dy[3], dz[3], degenerate = zero, d_max_squared = zero;
  for (int k = 0; k < 3; ++k) {
    V dd;
    gather_terms(terms, tris, k, dx[k], dy[k], dz[k], dd);
    degenerate = or_lanes(degenerate, greater(zero, dd));  // dd < 0
    d_max_squared = max_lanes(dd, d_max_squared);          // std::max(d_max_squared, dd)
  }
  const V sx = add(add(dx[0], dx[1]), dx[2]);
  const V sy = add(add(dy[0], dy[1]), dy[2]);
  const V sz = add(add(dz[0], dz[1]), dz[2]);
  auto dot_s = [&](V x, V y, V z) { return add(add(mul(sx, x), mul(sy, y)), mul(sz, z)); };
  const V len_squared = dot_s(sx, sy, sz);
  const V c0 = dot_s(dx[0], dy[0], dz[0]), c1 = dot_s(dx[1], dy[1], dz[1]),
          c2 = dot_s(dx[2], dy[2], dz[2]);
  const V c_min = min_lanes(c2, min_lanes(c1, c0));
  const V c_max = max_lanes(c2, max_lanes(c1, c0));
  const V eps = set1(options.barycentric_eps);
  const V lower = sub(mul(add(set1(1.0), eps), c_min), mul(eps, c_max));
  const double t = options.max_relative_residual + 1e-9;
  const V bound = mul(mul(set1(t * t), d_max_squared), len_squared);
  const V culled = and_lanes(and_lanes(greater(len_squared, set1(1e-24)), greater(lower, zero)),
                             greater(mul(lower, lower), bound));
  return movemask(andnot(degenerate, culled));
}
