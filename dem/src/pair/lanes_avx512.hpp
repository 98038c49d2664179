// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): eight doubles in one AVX-512 register as a lane type of the contact law
// (pair/law.hpp), for the eight-lane kernel of pair/kernel.cpp. Each operation is the one IEEE instruction of the
// double lane's (negation as a sign flip, select as a masked blend), so the law gives the same bits in either.
// As in lanes_avx2.hpp, the kernel that uses these lanes is [[gnu::flatten]] (GCC inlines a target-specific
// function into the law's templates only inside a caller of that target).
#pragma once

#include <immintrin.h>

namespace gouge::dem::pair::avx512 {

/// The result of a comparison: one bit per lane.
struct Mask {
    __mmask8 m;
};
/// Eight lanes of doubles.
struct Lanes {
    __m512d v;
    Lanes() = default;
    [[gnu::target("avx512f")]] Lanes(__m512d u) noexcept : v(u) {}           // NOLINT: a register is a lane vector
    [[gnu::target("avx512f")]] explicit Lanes(double d) noexcept : v(_mm512_set1_pd(d)) {}
};

[[gnu::target("avx512f")]] inline Lanes operator+(Lanes a, Lanes b) noexcept { return _mm512_add_pd(a.v, b.v); }
[[gnu::target("avx512f")]] inline Lanes operator-(Lanes a, Lanes b) noexcept { return _mm512_sub_pd(a.v, b.v); }
[[gnu::target("avx512f")]] inline Lanes operator*(Lanes a, Lanes b) noexcept { return _mm512_mul_pd(a.v, b.v); }
[[gnu::target("avx512f")]] inline Lanes operator/(Lanes a, Lanes b) noexcept { return _mm512_div_pd(a.v, b.v); }
[[gnu::target("avx512f,avx512dq")]] inline Lanes operator-(Lanes a) noexcept {
    return _mm512_xor_pd(a.v, _mm512_set1_pd(-0.0));
}
[[gnu::target("avx512f")]] inline Mask operator<(Lanes a, Lanes b) noexcept { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
[[gnu::target("avx512f")]] inline Mask operator<=(Lanes a, Lanes b) noexcept { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)}; }
[[gnu::target("avx512f")]] inline Mask operator>(Lanes a, Lanes b) noexcept { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
[[gnu::target("avx512f")]] inline Mask operator|(Mask a, Mask b) noexcept { return {static_cast<__mmask8>(a.m | b.m)}; }
[[gnu::target("avx512f")]] inline Lanes sqrt(Lanes a) noexcept { return _mm512_sqrt_pd(a.v); }
[[gnu::target("avx512f")]] inline Lanes select(Mask m, Lanes if_true, Lanes if_false) noexcept {
    return _mm512_mask_blend_pd(m.m, if_false.v, if_true.v);
}
/// The lanes where a mask holds, as the low eight bits.
[[gnu::target("avx512f")]] inline unsigned bits(Mask m) noexcept { return static_cast<unsigned>(m.m); }

}  // namespace gouge::dem::pair::avx512
