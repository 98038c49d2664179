// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): four doubles in one AVX2 register as a lane type of the contact law
// (pair/law.hpp), for the hand-written kernels of pair/kernel.cpp. Each operation is the one IEEE instruction of
// the double lane's (negation as a sign flip, select as a blend), so the law gives the same bits in either.
//
// The functions carry the AVX2 target but are not always_inline: the law's templates have no target, and GCC
// inlines a target-specific function into them only once they sit inside a caller of that target. The kernels
// that use these lanes are therefore [[gnu::flatten]], which inlines the law and these operations into them.
#pragma once

#include <immintrin.h>

namespace gouge::dem::pair::avx2 {

/// The result of a comparison: every bit of a lane set where it holds.
struct Mask {
    __m256d m;
};
/// Four lanes of doubles.
struct Lanes {
    __m256d v;
    Lanes() = default;
    [[gnu::target("avx2")]] Lanes(__m256d u) noexcept : v(u) {}           // NOLINT: a register is a lane vector
    [[gnu::target("avx2")]] explicit Lanes(double d) noexcept : v(_mm256_set1_pd(d)) {}
};

[[gnu::target("avx2")]] inline Lanes operator+(Lanes a, Lanes b) noexcept { return _mm256_add_pd(a.v, b.v); }
[[gnu::target("avx2")]] inline Lanes operator-(Lanes a, Lanes b) noexcept { return _mm256_sub_pd(a.v, b.v); }
[[gnu::target("avx2")]] inline Lanes operator*(Lanes a, Lanes b) noexcept { return _mm256_mul_pd(a.v, b.v); }
[[gnu::target("avx2")]] inline Lanes operator/(Lanes a, Lanes b) noexcept { return _mm256_div_pd(a.v, b.v); }
[[gnu::target("avx2")]] inline Lanes operator-(Lanes a) noexcept { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
[[gnu::target("avx2")]] inline Mask operator<(Lanes a, Lanes b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
[[gnu::target("avx2")]] inline Mask operator<=(Lanes a, Lanes b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
[[gnu::target("avx2")]] inline Mask operator>(Lanes a, Lanes b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
[[gnu::target("avx2")]] inline Mask operator|(Mask a, Mask b) noexcept { return {_mm256_or_pd(a.m, b.m)}; }
[[gnu::target("avx2")]] inline Lanes sqrt(Lanes a) noexcept { return _mm256_sqrt_pd(a.v); }
[[gnu::target("avx2")]] inline Lanes select(Mask m, Lanes if_true, Lanes if_false) noexcept {
    return _mm256_blendv_pd(if_false.v, if_true.v, m.m);
}
/// The lanes where a mask holds, as the low four bits.
[[gnu::target("avx2")]] inline unsigned bits(Mask m) noexcept { return static_cast<unsigned>(_mm256_movemask_pd(m.m)); }

}  // namespace gouge::dem::pair::avx2
