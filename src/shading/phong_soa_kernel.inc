// The Phong pixel shader's lane kernel (surface_shaders.cpp), included twice: with `Lanes`
// four SSE2 lanes wide (the baseline build), and eight AVX2 lanes wide under
// GLINT_AVX2_BEGIN (core/vector_isa.h). Lanes provides F (a register of kWidth floats) and the
// lane-wise IEEE operations below; nothing here calls an inline or template function that
// could be compiled under the AVX2 target and then shared with baseline code: the kernel
// reads plain fields only, Lanes::specular_power runs the includer's own copy of
// specular_power_core.inc, and the scalar specular_power (specular_power.cpp, out of line)
// keeps the baseline target.
//
// blinn_phong (blinn_phong.h) on kWidth fragments at once, with normalize(n) of the
// interpolated normal first, as PhongPixelShader's scalar path does. Every operation is the
// scalar code's, in its order: glm's dot is (x x' + y y') + z z', normalize is
// v * (1 / sqrt(dot(v, v))), max(a, 0) is (a < 0 ? 0 : a); sqrt and division round exactly as
// sqrtf and '/' in every lane. A light's term is added only in lanes with !(N.L <= 0) (a NaN
// N.L adds it, as the scalar test does), and its specular_power is used only there (the lanes
// give specular_power's bits: the same operations, specular_power.h). With k_s = 0 there is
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

// In three sweeps over the batch per light, so that the specular power (a long sequence in
// double, and the scalar call of a special lane, which clobbers every vector register) runs in
// a loop of its own, apart from the vectors the other sweeps keep in registers.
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
    // Sweep 2: the specular term k_s max(N.H, 0)^n in the groups with a lit lane, by
    // specular_power on the lanes (the unlit lanes' values are not read); a lane whose clamped
    // N.H is not positive and finite (0, -0, NaN, inf) takes specular_power's special values,
    // one lane at a time.
    if (specular) {
      const bool finite_n = std::isfinite(m.shininess);  // the loader's range: always
      const Lanes::F one = Lanes::set1(1.0f), inf = Lanes::set1(__builtin_inff());
      for (int g = 0; g < groups; ++g) {
        if (lit_bits[g] == 0) continue;
        const int i0 = W * g;
        const Lanes::F nh_raw = Lanes::load(n_dot_h + i0);
        const Lanes::F nh = Lanes::select(Lanes::cmplt(nh_raw, zero), zero, nh_raw);  // max(, 0)
        const Lanes::F regular = Lanes::select(Lanes::cmplt(zero, nh), Lanes::cmplt(nh, inf), zero);
        int special = lit_bits[g] & ~Lanes::movemask(regular);
        if (finite_n) {
          const Lanes::F p = Lanes::specular_power(Lanes::select(regular, nh, one), m.shininess);
          Lanes::store(spec + i0, Lanes::mul(Lanes::set1(m.k_s), p));
        } else {
          special = lit_bits[g];
        }
        for (; special != 0; special &= special - 1) {
          const int i = i0 + __builtin_ctz(unsigned(special));
          spec[i] = m.k_s * specular_power(n_dot_h[i] < 0.0f ? 0.0f : n_dot_h[i], m.shininess);
        }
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
