// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the doubles of one SIMD register as a lane type of the contact law
// (pair/law.hpp), written once for every instruction set. An instruction set is a tag type Isa in its own
// namespace with the register and mask types (Reg, MaskReg), beside the few functions
// whose instructions differ between sets, found by argument-dependent lookup: broadcast, compare<predicate>, the
// mask's |, sqrt, select, keep, bits, and for the integrator's passes widen and spread3 (lanes_avx2.hpp,
// lanes_avx512.hpp). Each operation is the one IEEE instruction of the double lane's (negation as a sign flip,
// select as a blend), so the law gives the same bits in every lane type.
//
// +, -, × and ÷ here are GCC's vector operators on the register type (which is what the intrinsics _mm256_add_pd,
// _mm512_add_pd, ... are), loads and stores unaligned copies. No function here carries a target, and the
// instruction set's functions carry theirs but are not always_inline: GCC inlines a function of a target only
// into a caller of that target. The kernels and passes that use these lanes are therefore [[gnu::flatten]]
// functions of the instruction set's target, which inline the law, these operations and the set's into them.
#pragma once

#include <immintrin.h>  // the comparison predicates _CMP_*

#include <cstddef>
#include <cstring>

namespace gouge::dem::pair::simd {

/// The result of a comparison, in the instruction set's mask type.
template <class Isa>
struct Mask {
    typename Isa::MaskReg m;
};

/// Isa::width doubles in one register.
template <class Isa>
struct Lanes {
    using Set = Isa;
    using Reg = typename Isa::Reg;
    static constexpr std::size_t width = sizeof(Reg) / sizeof(double);
    Reg v;
    Lanes() = default;
    Lanes(const Reg& u) noexcept : v(u) {}  // NOLINT: a register is a lane vector
    explicit Lanes(double d) noexcept : Lanes(broadcast(Isa{}, d)) {}
    /// width doubles from q (no alignment needed).
    [[nodiscard]] static Lanes load(const double* q) noexcept {
        Lanes u;
        std::memcpy(&u.v, q, sizeof u.v);
        return u;
    }
    /// The width doubles to q (no alignment needed).
    void store(double* q) const noexcept { std::memcpy(q, &v, sizeof v); }
};

template <class Isa>
inline Lanes<Isa> operator+(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    Lanes<Isa> r;
    r.v = a.v + b.v;
    return r;
}
template <class Isa>
inline Lanes<Isa> operator-(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    Lanes<Isa> r;
    r.v = a.v - b.v;
    return r;
}
template <class Isa>
inline Lanes<Isa> operator*(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    Lanes<Isa> r;
    r.v = a.v * b.v;
    return r;
}
template <class Isa>
inline Lanes<Isa> operator/(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    Lanes<Isa> r;
    r.v = a.v / b.v;
    return r;
}
/// The sign flipped (an exclusive or with -0.0), as the double lane's negation.
template <class Isa>
inline Lanes<Isa> operator-(const Lanes<Isa>& a) noexcept {
    Lanes<Isa> r;
    r.v = -a.v;
    return r;
}
// The ordered, non-signalling comparisons (false where a lane is NaN), as the double lane's; compare<P> takes
// the predicate of the AVX comparison instructions.
template <class Isa>
inline Mask<Isa> operator<(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    return compare<_CMP_LT_OQ>(a, b);
}
template <class Isa>
inline Mask<Isa> operator<=(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    return compare<_CMP_LE_OQ>(a, b);
}
template <class Isa>
inline Mask<Isa> operator>(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    return compare<_CMP_GT_OQ>(a, b);
}
template <class Isa>
inline Mask<Isa> operator>=(const Lanes<Isa>& a, const Lanes<Isa>& b) noexcept {
    return compare<_CMP_GE_OQ>(a, b);
}

/// The minimum image of separations along a periodic axis of length L, as PeriodicBox::minimum_image:
/// d - (d > L/2 ? L : (d < -L/2 ? -L : 0)), where d - (+-L) is exactly d -+ L and d - 0 == d.
template <class V>
struct MinimumImage {
    V half_L, neg_half_L, L, neg_L;
    MinimumImage(double half_length, double length) noexcept
        : half_L(half_length), neg_half_L(-half_length), L(length), neg_L(-length) {}
    V operator()(const V& d) const noexcept { return d - select(d > half_L, L, keep(d < neg_half_L, neg_L)); }
};

}  // namespace gouge::dem::pair::simd
