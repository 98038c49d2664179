// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): AVX2 as an instruction set of the lane types (pair/lanes.hpp): four
// doubles in a 256-bit register, comparisons as masks with every bit of a lane set, selects as blends. For the
// hand-written kernels of pair/kernel.cpp and the integrator's passes (integrator.cpp).
#pragma once

#include "lanes.hpp"

#include <immintrin.h>

namespace gouge::dem::pair::avx2 {

struct Isa {
    using Reg = __m256d;
    using MaskReg = __m256d;
};
using Lanes = simd::Lanes<Isa>;
using Mask = simd::Mask<Isa>;

[[gnu::target("avx2")]] inline Lanes broadcast(Isa, double d) noexcept { return _mm256_set1_pd(d); }
template <int P>
[[gnu::target("avx2")]] inline Mask compare(Lanes a, Lanes b) noexcept {
    return {_mm256_cmp_pd(a.v, b.v, P)};
}
[[gnu::target("avx2")]] inline Mask operator|(Mask a, Mask b) noexcept { return {_mm256_or_pd(a.m, b.m)}; }
[[gnu::target("avx2")]] inline Lanes sqrt(Lanes a) noexcept { return _mm256_sqrt_pd(a.v); }
[[gnu::target("avx2")]] inline Lanes select(Mask m, Lanes if_true, Lanes if_false) noexcept {
    return _mm256_blendv_pd(if_false.v, if_true.v, m.m);
}
/// u where the mask holds, +0.0 elsewhere (select(m, u, 0.0) in one instruction).
[[gnu::target("avx2")]] inline Lanes keep(Mask m, Lanes u) noexcept { return _mm256_and_pd(u.v, m.m); }
/// The lanes where a mask holds, as the low four bits.
[[gnu::target("avx2")]] inline unsigned bits(Mask m) noexcept { return static_cast<unsigned>(_mm256_movemask_pd(m.m)); }
/// Four floats from q, widened.
[[gnu::target("avx2")]] inline Lanes widen(Isa, const float* q) noexcept { return _mm256_cvtps_pd(_mm_loadu_ps(q)); }
/// Register U of a block of four grains' values g (one per grain) spread over their 12 components (x y z per
/// grain): grains (0 0 0 1), (1 1 2 2), (2 3 3 3).
template <int U>
[[gnu::target("avx2")]] inline Lanes spread3(Lanes g) noexcept {
    return _mm256_permute4x64_pd(g.v, U == 0 ? 0x40 : U == 1 ? 0xA5 : 0xFE);
}

}  // namespace gouge::dem::pair::avx2
