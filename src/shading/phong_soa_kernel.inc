// The Phong pixel shader's lane kernel (surface_shaders.cpp), included twice: with `Lanes`
// four SSE2 lanes wide (the baseline build), and eight AVX2 lanes wide under
// `#pragma GCC target("avx2")`. Lanes provides F (a register of kWidth floats) and the
// lane-wise IEEE operations below; nothing here calls an inline or template function that
// could be compiled under the AVX2 target and then shared with baseline code: the kernel
// reads plain fields only, and std::pow (defined before the pragma) keeps the baseline target.
//
// blinn_phong (blinn_phong.h) on kWidth fragments at once, with normalize(n) of the
// interpolated normal first, as PhongPixelShader's scalar path does. Every operation is the
// scalar code's, in its order: glm's dot is (x x' + y y') + z z', normalize is
// v * (1 / sqrt(dot(v, v))), max(a, 0) is (a < 0 ? 0 : a); sqrt and division round exactly as
// sqrtf and '/' in every lane. A light's term is added only in lanes with !(N.L <= 0) (a NaN
// N.L adds it, as the scalar test does), and std::pow runs only there. With k_s = 0 there is
// no specular term (material.h): neither H nor N.H is computed, and the term is k_s itself.

struct Vec3L {
  Lanes::F x, y, z;
};

inline Lanes::F dot(const Vec3L& a, const Vec3L& b) {
  return Lanes::add(Lanes::add(Lanes::mul(a.x, b.x), Lanes::mul(a.y, b.y)), Lanes::mul(a.z, b.z));
}

inline Vec3L normalize(const Vec3L& v) {
  const Lanes::F r = Lanes::div(Lanes::set1(1.0f), Lanes::sqrt(dot(v, v)));
  return {Lanes::mul(v.x, r), Lanes::mul(v.y, r), Lanes::mul(v.z, r)};
}

inline Vec3L splat(float x, float y, float z) {
  return {Lanes::set1(x), Lanes::set1(y), Lanes::set1(z)};
}

inline Vec3L load3(const float* x, const float* y, const float* z, int i0) {
  return {Lanes::load(x + i0), Lanes::load(y + i0), Lanes::load(z + i0)};
}

// In three sweeps over the batch per light, so that the std::pow calls run in a tight loop
// of their own (a call clobbers every vector register: inside the vector code it would spill
// and reload all of them, four times per group of fragments).
//  eye, to_eye: the view's eye position and direction to the eye, as floats.
//  normal: the normal's first varying (3 after the world position, or 0 where the vertex
//  shader hands the normal alone: then no light is a point light and there is no V to make,
//  so the position, varyings 0-2, is never read).
void shade(const Material& m, const ShaderLight* lights, int light_count, bool orthographic,
           const float eye[3], const float to_eye[3], int normal, const FragmentBatch& in,
           glm::vec4* color) {
  constexpr int W = Lanes::kWidth;
  constexpr int B = raster::kFragmentBatch;
  static_assert(B % W == 0, "a batch is whole groups of lanes");
  const float* V = in.varyings_soa;  // V[k * B + i]: world position 0-2 (normal = 3)
  const float* N = V + normal * B;   // N[k * B + i]: the normal, k = 0-2
  const int count = in.count, groups = (count + W - 1) / W;
  const Lanes::F zero = Lanes::zero();
  // Per fragment (SoA over the batch): the unit normal and view vector, the colour so far.
  alignas(32) float nx[B], ny[B], nz[B], vx[B], vy[B], vz[B], cr[B], cg[B], cb[B];
  // V is needed only for H, and H only for a specular term.
  const bool specular = m.k_s != 0.0f;
  const float ambient_r = m.k_a * m.albedo.x, ambient_g = m.k_a * m.albedo.y,
              ambient_b = m.k_a * m.albedo.z;
  for (int g = 0; g < groups; ++g) {
    const int i0 = W * g;
    const Vec3L n = normalize(load3(N, N + B, N + 2 * B, i0));
    Lanes::store(nx + i0, n.x), Lanes::store(ny + i0, n.y), Lanes::store(nz + i0, n.z);
    if (!orthographic && specular) {
      const Vec3L v = normalize({Lanes::sub(Lanes::set1(eye[0]), Lanes::load(V + 0 * B + i0)),
                                 Lanes::sub(Lanes::set1(eye[1]), Lanes::load(V + 1 * B + i0)),
                                 Lanes::sub(Lanes::set1(eye[2]), Lanes::load(V + 2 * B + i0))});
      Lanes::store(vx + i0, v.x), Lanes::store(vy + i0, v.y), Lanes::store(vz + i0, v.z);
    }
    Lanes::store(cr + i0, Lanes::set1(ambient_r));
    Lanes::store(cg + i0, Lanes::set1(ambient_g));
    Lanes::store(cb + i0, Lanes::set1(ambient_b));
  }
  alignas(32) float n_dot_l[B], n_dot_h[B], spec[B];
  int32_t lit_bits[B / W];  // bit j of group g: fragment W g + j is lit
  for (int li = 0; li < light_count; ++li) {
    const ShaderLight& light = lights[li];
    // Sweep 1: N.L, which lanes are lit, and (with a specular term) N.H.
    int any_lit = 0;
    for (int g = 0; g < groups; ++g) {
      const int i0 = W * g;
      const int lanes = count - i0 < W ? count - i0 : W;
      const Vec3L p = load3(V + 0 * B, V + 1 * B, V + 2 * B, i0);
      const Vec3L n = load3(nx, ny, nz, i0);
      const Vec3L l = light.point ? normalize({Lanes::sub(Lanes::set1(light.vector.x), p.x),
                                               Lanes::sub(Lanes::set1(light.vector.y), p.y),
                                               Lanes::sub(Lanes::set1(light.vector.z), p.z)})
                                  : splat(light.vector.x, light.vector.y, light.vector.z);
      const Lanes::F nl = dot(n, l);
      Lanes::store(n_dot_l + i0, nl);
      lit_bits[g] = Lanes::movemask(Lanes::cmpnle(nl, zero)) & ((1 << lanes) - 1);
      any_lit |= lit_bits[g];
      if (lit_bits[g] == 0 || !specular) continue;
      const Vec3L v = orthographic ? splat(to_eye[0], to_eye[1], to_eye[2]) : load3(vx, vy, vz, i0);
      const Vec3L h = normalize({Lanes::add(l.x, v.x), Lanes::add(l.y, v.y), Lanes::add(l.z, v.z)});
      Lanes::store(n_dot_h + i0, dot(n, h));
    }
    if (!any_lit) continue;
    // Sweep 2: the specular term, scalar (std::pow), only in lit lanes.
    if (specular) {
      for (int i = 0; i < count; ++i) {
        spec[i] = 0.0f;
        if (!(lit_bits[i / W] & (1 << (i % W)))) continue;
        const float nh = n_dot_h[i] < 0.0f ? 0.0f : n_dot_h[i];  // glm::max(n_dot_h, 0)
        spec[i] = m.k_s * std::pow(nh, m.shininess);
      }
    }
    // Sweep 3: c += light colour * (k_d N.L albedo + spec), in lit lanes.
    for (int g = 0; g < groups; ++g) {
      if (lit_bits[g] == 0) continue;
      const int i0 = W * g;
      const Lanes::F lit = Lanes::cmpnle(Lanes::load(n_dot_l + i0), zero);
      const Lanes::F s = specular ? Lanes::load(spec + i0) : Lanes::set1(m.k_s);
      const Lanes::F kd_n_dot_l = Lanes::mul(Lanes::set1(m.k_d), Lanes::load(n_dot_l + i0));
      const Lanes::F tx = Lanes::add(Lanes::mul(kd_n_dot_l, Lanes::set1(m.albedo.x)), s);
      const Lanes::F ty = Lanes::add(Lanes::mul(kd_n_dot_l, Lanes::set1(m.albedo.y)), s);
      const Lanes::F tz = Lanes::add(Lanes::mul(kd_n_dot_l, Lanes::set1(m.albedo.z)), s);
      const Lanes::F r = Lanes::load(cr + i0), gg = Lanes::load(cg + i0), b = Lanes::load(cb + i0);
      Lanes::store(cr + i0, Lanes::select(
                                lit, Lanes::add(r, Lanes::mul(Lanes::set1(light.color.x), tx)), r));
      Lanes::store(
          cg + i0,
          Lanes::select(lit, Lanes::add(gg, Lanes::mul(Lanes::set1(light.color.y), ty)), gg));
      Lanes::store(cb + i0, Lanes::select(
                                lit, Lanes::add(b, Lanes::mul(Lanes::set1(light.color.z), tz)), b));
    }
  }
  // Transpose the lanes to (r, g, b, 1) per fragment, four at a time (SSE).
  for (int i0 = 0; i0 < count; i0 += 4) {
    const int lanes = count - i0 < 4 ? count - i0 : 4;
    __m128 r = _mm_load_ps(cr + i0), gg = _mm_load_ps(cg + i0), b = _mm_load_ps(cb + i0),
           a = _mm_set1_ps(1.0f);
    _MM_TRANSPOSE4_PS(r, gg, b, a);
    // Explicit stores (a loop over an array of the four would become a rep movs).
    _mm_storeu_ps(&color[i0].x, r);
    if (lanes > 1) _mm_storeu_ps(&color[i0 + 1].x, gg);
    if (lanes > 2) _mm_storeu_ps(&color[i0 + 2].x, b);
    if (lanes > 3) _mm_storeu_ps(&color[i0 + 3].x, a);
  }
}
