// glint/shading/specular_power.h -- x^n for the Blinn-Phong specular term, glint's own, so
// that the reference's specular bits depend on no C library.
//
// Conventions: x is the clamped cosine max(N.H, 0) (so x >= 0, or NaN where the normal was
// NaN), n the material's shininess (material.h; the scene loader's range [0, 1e6]). The
// result is a float: the exact x^n rounded to float in all but rare cases (the error is below
// 1 ulp everywhere; tests/shading/specular_power_test.cpp measures both against long double
// powl, beside glibc's powf).
//
// Why glint's own and not std::pow: the Phong pixel shader evaluates the term eight lanes at a
// time, and a library's powf is scalar (one call a fragment; 15-22 % of the knot1.off frame's
// samples). A vector version gives the same bits as the scalar one only if both are the same
// operations, which a C library does not promise (glibc picks an FMA or a plain build of powf
// at load time, by CPU). Here the scalar function and the shader's lanes run one operation
// sequence (src/shading/specular_power_core.inc) in double, with no fused multiply-add, so
// the term is the same on every machine, library and lane width: an integer n in [1, 1024]
// (the shininess of nearly every material) by repeated squaring, any other n as
// 2^(n log2 x) by series.
//
// Special values, as C's powf gives them for x >= 0: x^0 = 1 for every x (NaN too);
// 0^n = 0 and inf^n = inf for n > 0; NaN^n = NaN for n != 0. A negative x (never passed by
// the shaders, which clamp) gives NaN. A non-finite n is outside the contract and is handed to
// std::pow.
#pragma once

namespace glint::shading {

float specular_power(float x, float n);

}  // namespace glint::shading
