// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the lane type of pair/lanes.hpp on AVX-512F, eight doubles a register.
// A comparison yields a mask register (__mmask8, one bit a lane), a select is a masked blend and keep a zeroing
// move. Used by the eight-lane pair kernel (pair/kernel.cpp) and the integrator's blocks of eight grains.
#pragma once

#include "lanes.hpp"

#include <immintrin.h>

namespace gouge::dem::pair::avx512 {

struct Isa {
    using Reg = __m512d;
    using MaskReg = __mmask8;
};
using Lanes = simd::Lanes<Isa>;
using Mask = simd::Mask<Isa>;

// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() (a self-initialised variable) as the unused pass-through
// operand of their unmasked forms, which -W(maybe-)uninitialized reports at every inlined use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
[[gnu::target("avx512f")]] inline Lanes broadcast(Isa, double d) noexcept { return _mm512_set1_pd(d); }
template <int P>
[[gnu::target("avx512f")]] inline Mask compare(Lanes a, Lanes b) noexcept {
    return {_mm512_cmp_pd_mask(a.v, b.v, P)};
}
inline Mask operator|(Mask a, Mask b) noexcept { return {static_cast<__mmask8>(a.m | b.m)}; }
[[gnu::target("avx512f")]] inline Lanes sqrt(Lanes a) noexcept { return _mm512_sqrt_pd(a.v); }
[[gnu::target("avx512f")]] inline Lanes select(Mask m, Lanes if_true, Lanes if_false) noexcept {
    return _mm512_mask_blend_pd(m.m, if_false.v, if_true.v);
}
/// u where the mask holds, +0.0 elsewhere (select(m, u, 0.0) in one instruction).
[[gnu::target("avx512f")]] inline Lanes keep(Mask m, Lanes u) noexcept { return _mm512_maskz_mov_pd(m.m, u.v); }
/// The lanes where a mask holds, as the low eight bits.
inline unsigned bits(Mask m) noexcept { return m.m; }
/// Eight floats from q, widened.
[[gnu::target("avx512f")]] inline Lanes widen(Isa, const float* q) noexcept { return _mm512_cvtps_pd(_mm256_loadu_ps(q)); }
/// Register U of a block of eight grains' values g (one per grain) spread over their 24 components (x y z per
/// grain): grains (0 0 0 1 1 1 2 2), (2 3 3 3 4 4 4 5), (5 5 6 6 6 7 7 7).
template <int U>
[[gnu::target("avx512f")]] inline Lanes spread3(Lanes g) noexcept {
    const __m512i grain = U == 0   ? _mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2)
                          : U == 1 ? _mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5)
                                   : _mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7);
    return _mm512_permutexvar_pd(grain, g.v);
}
#pragma GCC diagnostic pop

}  // namespace gouge::dem::pair::avx512
