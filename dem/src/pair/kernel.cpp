// SPDX-License-Identifier: MIT
// The engine's pair-force host: gather (overlap test, pack the touching pairs), the contact law's kernels,
// scatter in a fixed order. See kernel.hpp.
#include "kernel.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>

#if GOUGE_DEM_AVX2
#include "lanes_avx2.hpp"
#include "lanes_avx512.hpp"

#include <immintrin.h>
#endif

namespace gouge::dem::detail {

// PeriodicBox::minimum_image as a shift to subtract (d - (+-L) is exactly d -+ L, d - 0 == d), written as two
// plain selects so that the loops using it vectorise.
[[gnu::always_inline]] inline double min_image_shift(double d, double half_L, double L) noexcept {
    const double low = d < -half_L ? -L : 0.0;
    return d > half_L ? L : low;
}

[[gnu::always_inline]] inline std::size_t padded(std::size_t n) noexcept { return (n + pad - 1) / pad * pad; }

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Vector3d arrays are read as packed doubles");

void PairBuffer::reserve(std::size_t pairs) {
    if (pairs > cap_) {
        cap_ = padded(pairs);  // whole vectors (and cache lines) per field
        data_.assign(n_fields * cap_, 0.0);
        out_.assign(out_stride * cap_, 0.0);
        s_.resize(cap_ + pad);
        live_.resize(cap_);
    }
}

// Pass 1a, SIMD: the overlap test of listed pairs (rows i0 + ro[q], partners pj[q]; the minimum image as
// PeriodicBox::minimum_image's, where d - (+-L) is exactly d -+ L and d - 0 == d). Reads positions and radii only.
// The flags (1 or 0) go to flag[q]. The kernels test the packed pairs in the same way (pair_kernel_*).
[[gnu::always_inline]] inline bool touches(const double* __restrict x, const double* __restrict rad, std::size_t i,
                                           std::size_t j, double half_L, double L) noexcept {
    double rx = x[3 * i] - x[3 * j], ry = x[3 * i + 1] - x[3 * j + 1];
    const double rz = x[3 * i + 2] - x[3 * j + 2];
    rx -= min_image_shift(rx, half_L, L);
    ry -= min_image_shift(ry, half_L, L);
    const double R = rad[i] + rad[j];
    return (rx * rx + ry * ry) + rz * rz < R * R;  // false for NaN too (then not touching)
}

// The chunk's listed pairs [b, n) (numbered from its first one): rows i0 + ro, partners pj.
[[gnu::always_inline]] inline void touch_loop(const PairParams& p, const double* __restrict x, const double* __restrict rad,
                                              std::size_t i0, const std::uint8_t* __restrict ro,
                                              const index_t* __restrict pj, std::size_t b, std::size_t n,
                                              std::uint8_t* __restrict flag) noexcept {
    const double half_L = p.half_L, L = p.L;
#pragma omp simd
    for (std::size_t k = b; k < n; ++k) flag[k] = touches(x, rad, i0 + ro[k], pj[k], half_L, L) ? 1 : 0;
}

GOUGE_DEM_CLONES void touch_test_plain(const PairParams& p, const double* __restrict x, const double* __restrict rad,
                                       std::size_t i0, const std::uint8_t* __restrict ro, const index_t* __restrict pj,
                                       std::size_t b, std::size_t n, std::uint8_t* __restrict flag) noexcept {
    touch_loop(p, x, rad, i0, ro, pj, b, n, flag);
}

#if GOUGE_DEM_AVX2
// The same test with AVX2, four pairs at a time: a particle's three coordinates come in as one masked
// 256-bit load (the fourth lane is neither read nor faulted on) and four separations are transposed into
// x, y, z vectors. The compiler turns touch_loop's indexed reads into one scalar load and insert per
// double, the loop's bottleneck. Same IEEE operations, so the same flags. Returns where the plain loop takes
// over (the last n mod 4 pairs).
// The low four (eight) bits of a compare mask as four (eight) bytes 0 or 1 (little endian: lane e is byte e).
inline constexpr auto mask_bytes4 = [] {
    std::array<std::uint32_t, 16> b{};
    for (std::uint32_t m = 0; m < 16; ++m)
        for (std::uint32_t e = 0; e < 4; ++e) b[m] |= ((m >> e) & 1u) << (8 * e);
    return b;
}();
inline constexpr auto mask_bytes8 = [] {
    std::array<std::uint64_t, 256> b{};
    for (std::uint64_t m = 0; m < 256; ++m)
        for (std::uint64_t e = 0; e < 8; ++e) b[m] |= ((m >> e) & 1u) << (8 * e);
    return b;
}();

[[gnu::target("avx2"), gnu::flatten]] std::size_t touch_test_avx2(const PairParams& p, const double* __restrict x,
                                                                  const double* __restrict rad, std::size_t r0,
                                                                  const std::uint8_t* __restrict ro,
                                                                  const index_t* __restrict pj, std::size_t n,
                                                                  std::uint8_t* __restrict flag) noexcept {
    const __m256i m3 = _mm256_setr_epi64x(-1, -1, -1, 0);
    const pair::simd::MinimumImage<pair::avx2::Lanes> image(p.half_L, p.L);
    std::size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        const std::size_t i0 = r0 + ro[k], i1 = r0 + ro[k + 1], i2 = r0 + ro[k + 2], i3 = r0 + ro[k + 3];
        const std::size_t j0 = pj[k], j1 = pj[k + 1], j2 = pj[k + 2], j3 = pj[k + 3];
        const __m256d r0 = _mm256_sub_pd(_mm256_maskload_pd(x + 3 * i0, m3), _mm256_maskload_pd(x + 3 * j0, m3));
        const __m256d r1 = _mm256_sub_pd(_mm256_maskload_pd(x + 3 * i1, m3), _mm256_maskload_pd(x + 3 * j1, m3));
        const __m256d r2 = _mm256_sub_pd(_mm256_maskload_pd(x + 3 * i2, m3), _mm256_maskload_pd(x + 3 * j2, m3));
        const __m256d r3 = _mm256_sub_pd(_mm256_maskload_pd(x + 3 * i3, m3), _mm256_maskload_pd(x + 3 * j3, m3));
        const __m256d t0 = _mm256_unpacklo_pd(r0, r1);  // r0.x r1.x r0.z r1.z
        const __m256d t1 = _mm256_unpackhi_pd(r0, r1);  // r0.y r1.y . .
        const __m256d t2 = _mm256_unpacklo_pd(r2, r3);
        const __m256d t3 = _mm256_unpackhi_pd(r2, r3);
        const __m256d rx = image(_mm256_permute2f128_pd(t0, t2, 0x20)).v;
        const __m256d ry = image(_mm256_permute2f128_pd(t1, t3, 0x20)).v;
        const __m256d rz = _mm256_permute2f128_pd(t0, t2, 0x31);
        const __m256d R = _mm256_setr_pd(rad[i0] + rad[j0], rad[i1] + rad[j1], rad[i2] + rad[j2], rad[i3] + rad[j3]);
        const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)), _mm256_mul_pd(rz, rz));
        const __m256d t = _mm256_cmp_pd(d2, _mm256_mul_pd(R, R), _CMP_LT_OQ);  // false for NaN too
        std::memcpy(flag + k, &mask_bytes4[static_cast<unsigned>(_mm256_movemask_pd(t))], 4);
    }
    return k;
}
#endif

// Pass 1a on the n pairs (i0 + ro[q], pj[q]), picking the AVX2 form where the CPU has it; touch_test: on every
// listed pair of the rows [i0, i1) (one chunk).
void touch_pairs(const PairParams& p, const PairArrays& a, std::size_t i0, const std::uint8_t* ro, const index_t* pj,
                 std::size_t n, std::uint8_t* flag) noexcept {
    std::size_t b = 0;
#if GOUGE_DEM_AVX2
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) b = touch_test_avx2(p, a.x[0].data(), a.rad, i0, ro, pj, n, flag);
#endif
    touch_test_plain(p, a.x[0].data(), a.rad, i0, ro, pj, b, n, flag);
}
void touch_test(const PairParams& p, const PairArrays& a, std::size_t i0, std::size_t i1, std::uint8_t* flag) noexcept {
    const std::size_t k0 = a.row_start[i0];
    touch_pairs(p, a, i0, a.row_offset + k0, a.pj + k0, a.row_start[i1] - k0, flag);
}

namespace {

// Pads n packed pairs to whole vectors with copies of the last one (finite results, its own overlap again), so
// that the kernel has no scalar remainder loop; the scatter reads only the first n results. The buffer holds
// padded(listed pairs) >= padded(n) entries.
void pad_packed(PairBuffer& buf, std::size_t n) noexcept {
    index_t* __restrict B_k = buf.k();
    std::uint8_t* __restrict B_r = buf.r();
    index_t* __restrict B_j = buf.j();
    for (std::size_t c = n; n > 0 && c < padded(n); ++c) {
        B_k[c] = B_k[n - 1];
        B_r[c] = B_r[n - 1];
        B_j[c] = B_j[n - 1];
        for (std::size_t d = 0; d < 3; ++d) buf.spring(d)[c] = buf.spring(d)[n - 1];
    }
}

// Pass 1: the touching pairs of the chunk [i0, i1) in its region of the persistent packed lists (a.packed), in the
// visiting order (rows descending, ascending j within a row), which buf then points to: the packing that an
// overlap test of every listed pair would make. A chunk with a packing keeps it and tests only its pairs that did
// not touch (a packed pair that stops touching is found by the kernel, and the scatter leaves it out: the sums of
// a packing without it; the next pass takes it out of the packing, in order); the pairs that touch now are merged
// in. A chunk without a packing (after a rebuild or a load) is tested whole and packed (no branch), its springs
// from the contact store.
std::size_t gather(const PairParams& p, const PairArrays& a, std::size_t i0, std::size_t i1, PairBuffer& buf) noexcept {
    // scratch until the kernel writes Sov (a char type may alias the doubles)
    auto* __restrict flag = reinterpret_cast<std::uint8_t*>(buf[PairBuffer::Sov]);
    const index_t* __restrict row_start = a.row_start;
    const std::size_t c = i0 / chunk_rows, m0 = row_start[i0], m1 = row_start[i1];
    const std::size_t off = PackedLists::region(a.packed.length, m1, c);
    index_t* __restrict K = a.packed.k + off;
    std::uint8_t* __restrict R = a.packed.r + off;
    index_t* __restrict J = a.packed.j + off;
    double* __restrict P_s[3] = {a.packed.sx + off, a.packed.sy + off, a.packed.sz + off};
    buf.use_packed(i0, K, R, J, P_s[0], P_s[1], P_s[2]);
    std::uint8_t* __restrict touch = a.touching;
    {
        const index_t pn = a.packed.n[c];
        if (pn != PackedLists::invalid) {
            std::size_t n = pn & ~PackedLists::dirty, nc = (m1 - m0) - n;
            if ((pn & PackedLists::dirty) != 0) {
                // Packed pairs stopped touching (the scatter left them out and zeroed their springs, and their
                // flags): out of the packed pairs, which keep their order, and onto the end of the others.
                auto* __restrict sk = reinterpret_cast<index_t*>(buf[PairBuffer::Stx]);
                auto* __restrict sj = reinterpret_cast<index_t*>(buf[PairBuffer::Sty]);
                auto* __restrict sr = reinterpret_cast<std::uint8_t*>(buf[PairBuffer::Stz]);
                std::size_t w = 0, out = 0;
                for (std::size_t q = 0; q < n; ++q) {
                    if (touch[K[q]] != 0) {
                        K[w] = K[q];
                        R[w] = R[q];
                        J[w] = J[q];
                        for (std::size_t d = 0; d < 3; ++d) P_s[d][w] = P_s[d][q];
                        ++w;
                    } else {
                        sk[out] = K[q];
                        sr[out] = R[q];
                        sj[out] = static_cast<index_t>(J[q] + i0);
                        ++out;
                    }
                }
                for (std::size_t q = 0; q < nc; ++q) {  // the others move down (w < n)
                    K[w + pad + q] = K[n + pad + q];
                    R[w + pad + q] = R[n + pad + q];
                    J[w + pad + q] = J[n + pad + q];
                }
                for (std::size_t q = 0; q < out; ++q) {
                    K[w + pad + nc + q] = sk[q];
                    R[w + pad + nc + q] = sr[q];
                    J[w + pad + nc + q] = sj[q];
                }
                n = w;
                nc += out;
                pad_packed(buf, n);
                a.packed.n[c] = static_cast<index_t>(n);
            }
            const std::size_t t0 = n + pad;
            touch_pairs(p, a, i0, R + t0, J + t0, nc, flag);
            unsigned any = 0;
#pragma omp simd reduction(| : any)
            for (std::size_t q = 0; q < nc; ++q) any |= flag[q];
            if (any == 0) return n;
            // Pairs started touching: into the packed pairs in the visiting order (rows descending, then list
            // order), each with a zero spring, as a packing would put them; the others close up behind them.
            auto* __restrict nk = reinterpret_cast<index_t*>(buf[PairBuffer::Stx]);
            auto* __restrict nj = reinterpret_cast<index_t*>(buf[PairBuffer::Sty]);
            auto* __restrict nr = reinterpret_cast<std::uint8_t*>(buf[PairBuffer::Stz]);
            std::size_t added = 0;
            for (std::size_t q = 0; q < nc; ++q) {
                const std::size_t e = t0 + q;
                if (flag[q] != 0) {
                    // insertion in visiting order among the few added so far
                    std::size_t at = added++;
                    while (at > 0 && (nr[at - 1] < R[e] || (nr[at - 1] == R[e] && nk[at - 1] > K[e]))) {
                        nk[at] = nk[at - 1];
                        nr[at] = nr[at - 1];
                        nj[at] = nj[at - 1];
                        --at;
                    }
                    nk[at] = K[e];
                    nr[at] = R[e];
                    nj[at] = static_cast<index_t>(J[e] - i0);
                    touch[K[e]] = 1;
                }
            }
            // the others that stay, in place order, moved up behind the grown packed pairs (from the end down)
            {
                std::size_t dst = n + added + pad + (nc - added);
                for (std::size_t q = nc; q-- > 0;) {
                    const std::size_t e = t0 + q;
                    if (touch[K[e]] == 0) {
                        --dst;
                        K[dst] = K[e];
                        R[dst] = R[e];
                        J[dst] = J[e];
                    }
                }
            }
            // merge from the end down: the packed pairs [0, n) and the added ones, both in visiting order
            {
                std::size_t u = n, v = added, dst = n + added;
                while (v > 0) {
                    const bool take_old = u > 0 && (R[u - 1] < nr[v - 1] || (R[u - 1] == nr[v - 1] && K[u - 1] > nk[v - 1]));
                    --dst;
                    if (take_old) {
                        --u;
                        K[dst] = K[u];
                        R[dst] = R[u];
                        J[dst] = J[u];
                        for (std::size_t d = 0; d < 3; ++d) P_s[d][dst] = P_s[d][u];
                    } else {
                        --v;
                        K[dst] = nk[v];
                        R[dst] = nr[v];
                        J[dst] = nj[v];
                        for (std::size_t d = 0; d < 3; ++d) P_s[d][dst] = 0.0;
                    }
                }
            }
            n += added;
            pad_packed(buf, n);
            a.packed.n[c] = static_cast<index_t>(n);
            return n;
        }
    }
    touch_test(p, a, i0, i1, flag);
    const index_t* __restrict pj = a.pj;
    // Every listed pair's spring from the contact store, by list position (in the kernel's scratch, free until the
    // kernel); element by element: an empty contact store has delta == nullptr, which must not be dereferenced.
    double* __restrict S_d[3] = {buf[PairBuffer::Sdx], buf[PairBuffer::Sdy], buf[PairBuffer::Sdz]};
    {
        const Eigen::Vector3d* __restrict ds = a.delta;
        for (std::size_t k = m0; k < m1; ++k)
            for (std::size_t d = 0; d < 3; ++d) S_d[d][k - m0] = ds[k][d];
    }
    // A pair that does not touch forgets its spring: only the touching pairs' springs are packed. The others go
    // to the end of the region, from its last entry down (their j absolute): they end at n + pad, and the
    // stray writes of the touching ones at n + pad - 1, past the padding.
    std::size_t n = 0, last = (m1 - m0) + pad - 1;
    // The visiting order row by row: rows descending, each row's pairs k in list order.
    for (std::size_t i = i1; i-- > i0;) {
        for (index_t k = row_start[i]; k < row_start[i + 1]; ++k) {
            const std::uint8_t t = flag[k - m0];
            K[n] = k;
            R[n] = static_cast<std::uint8_t>(i - i0);
            J[n] = static_cast<index_t>(pj[k] - i0);
            for (std::size_t d = 0; d < 3; ++d) P_s[d][n] = S_d[d][k - m0];
            K[last] = k;
            R[last] = static_cast<std::uint8_t>(i - i0);
            J[last] = pj[k];
            touch[k] = t;
            n += t;
            last -= 1u - t;
        }
    }
    pad_packed(buf, n);
    a.packed.n[c] = static_cast<index_t>(n);
    return n;
}

}  // namespace

// Pass 2, portable: the contact law (pair/law.hpp) on the n packed pairs on doubles, one SIMD loop, every
// branch a select. Returns the largest overlap.
template <SlidingRule R>
[[gnu::always_inline]] inline double pair_kernel_plain_body(const PairParams& p, const PairArrays& a, PairBuffer& buf,
                                                            std::size_t n) noexcept {
    // the packed pairs' rows and partners count from the chunk's first row, row0 (PackedLists)
    const std::size_t row0 = buf.row0();
    const double* __restrict x = a.x[0].data() + 3 * row0;
    const double* __restrict v = a.v[0].data() + 3 * row0;
    const double* __restrict w = a.w[0].data() + 3 * row0;
    const double* __restrict rad = a.rad + row0;
    const std::uint8_t* __restrict B_r = buf.r();
    const index_t* __restrict B_j = buf.j();
    double* __restrict P_sx = buf.spring(0);
    double* __restrict P_sy = buf.spring(1);
    double* __restrict P_sz = buf.spring(2);
    double* __restrict B_o = buf.out();
    std::uint8_t* __restrict B_live = buf.live();
    constexpr std::size_t S = PairBuffer::out_stride;
    const double half_L = p.half_L, L = p.L;
    const pair::Constants<double> law = p.law;
    const std::size_t n_pad = padded(n);  // the caller filled the padding (pad_packed)
    double h_max = 0.0;
#pragma omp simd reduction(max : h_max)
    for (std::size_t c = 0; c < n_pad; ++c) {
        const std::size_t i = B_r[c], j = B_j[c];  // from row0
        // the separation exactly as in gather()
        double rx = x[3 * i] - x[3 * j], ry = x[3 * i + 1] - x[3 * j + 1];
        const double rz = x[3 * i + 2] - x[3 * j + 2];
        rx -= min_image_shift(rx, half_L, L);
        ry -= min_image_shift(ry, half_L, L);
        const double Ri = rad[i], Rj = rad[j];
        const pair::Vec3<double> vij{v[3 * i] - v[3 * j], v[3 * i + 1] - v[3 * j + 1], v[3 * i + 2] - v[3 * j + 2]};
        const pair::Vec3<double> arm{pair::spin_arm(Ri, w[3 * i], Rj, w[3 * j]),
                                     pair::spin_arm(Ri, w[3 * i + 1], Rj, w[3 * j + 1]),
                                     pair::spin_arm(Ri, w[3 * i + 2], Rj, w[3 * j + 2])};
        const auto e = pair::evaluate<R>(law, {rx, ry, rz}, vij, arm, Ri, Rj, {P_sx[c], P_sy[c], P_sz[c]});
        const double R_ij = Ri + Rj;
        const bool touches = (rx * rx + ry * ry) + rz * rz < R_ij * R_ij;  // as the packing's test
        B_live[c] = touches ? 1 : 0;
        const pair::Result<double>& out = e.result;
        P_sx[c] = out.delta.x;
        P_sy[c] = out.delta.y;
        P_sz[c] = out.delta.z;
        B_o[S * c] = out.force.F.x;
        B_o[S * c + 1] = out.force.F.y;
        B_o[S * c + 2] = out.force.F.z;
        B_o[S * c + 4] = out.force.C.x;
        B_o[S * c + 5] = out.force.C.y;
        B_o[S * c + 6] = out.force.C.z;
        h_max = std::max(h_max, touches ? out.overlap : 0.0);  // (h_max >= 0)
    }
    return h_max;
}

template <SlidingRule R>
[[gnu::noinline]] double pair_kernel_plain_rule(const PairParams& p, const PairArrays& a, PairBuffer& buf,
                                                std::size_t n) noexcept {
    return pair_kernel_plain_body<R>(p, a, buf, n);
}
double pair_kernel_plain(const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    return p.rule == SlidingRule::paper ? pair_kernel_plain_rule<SlidingRule::paper>(p, a, buf, n)
                                        : pair_kernel_plain_rule<SlidingRule::linear_history>(p, a, buf, n);
}

#if GOUGE_DEM_AVX2
// Three consecutive doubles of a particle (or a spring) as one 256-bit vector; the fourth lane is neither read
// nor faulted on.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d load3(const double* q, __m256i m3) noexcept {
    return _mm256_maskload_pd(q, m3);
}
// Four (x, y, z, .) vectors of four pairs into x, y, z vectors of the pairs.
[[gnu::target("avx2"), gnu::always_inline]] inline pair::Vec3<pair::avx2::Lanes> transpose3(__m256d r0, __m256d r1,
                                                                                            __m256d r2,
                                                                                            __m256d r3) noexcept {
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1);  // r0.x r1.x r0.z r1.z
    const __m256d t1 = _mm256_unpackhi_pd(r0, r1);  // r0.y r1.y . .
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3);
    const __m256d t3 = _mm256_unpackhi_pd(r2, r3);
    return {_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
            _mm256_permute2f128_pd(t0, t2, 0x31)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d sub(__m256d u, __m256d t) noexcept { return _mm256_sub_pd(u, t); }
// f[l[0..3]]
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d at(const double* __restrict f, const index_t* l) noexcept {
    return _mm256_setr_pd(f[l[0]], f[l[1]], f[l[2]], f[l[3]]);
}
// Three arrays of one quantity's x, y, z components, passed by value (so that the pointers stay in registers).
struct Columns {
    double* __restrict x;
    double* __restrict y;
    double* __restrict z;
};
[[gnu::always_inline]] inline Columns columns(PairBuffer& buf, PairBuffer::Field x, PairBuffer::Field y,
                                              PairBuffer::Field z) noexcept {
    return {buf[x], buf[y], buf[z]};
}
[[gnu::target("avx2"), gnu::always_inline]] inline pair::Vec3<pair::avx2::Lanes> at3(Columns f, const index_t* l) noexcept {
    return {at(f.x, l), at(f.y, l), at(f.z, l)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline pair::Vec3<pair::avx2::Lanes> load_v3(Columns f, std::size_t c) noexcept {
    return {_mm256_loadu_pd(f.x + c), _mm256_loadu_pd(f.y + c), _mm256_loadu_pd(f.z + c)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline void store_v3(Columns f, std::size_t c,
                                                                 const pair::Vec3<pair::avx2::Lanes>& u) noexcept {
    _mm256_storeu_pd(f.x + c, u.x.v);
    _mm256_storeu_pd(f.y + c, u.y.v);
    _mm256_storeu_pd(f.z + c, u.z.v);
}
// Four pairs' x, y, z lanes as four (x, y, z, 0) rows at q, q + S, q + 2 S, q + 3 S (S = PairBuffer::out_stride).
[[gnu::target("avx2"), gnu::always_inline]] inline void store_rows(double* __restrict q,
                                                                   const pair::Vec3<pair::avx2::Lanes>& u) noexcept {
    constexpr std::size_t S = PairBuffer::out_stride;
    const __m256d xy_lo = _mm256_unpacklo_pd(u.x.v, u.y.v);               // x0 y0 x2 y2
    const __m256d xy_hi = _mm256_unpackhi_pd(u.x.v, u.y.v);               // x1 y1 x3 y3
    const __m256d z_lo = _mm256_unpacklo_pd(u.z.v, _mm256_setzero_pd());  // z0 0 z2 0
    const __m256d z_hi = _mm256_unpackhi_pd(u.z.v, _mm256_setzero_pd());  // z1 0 z3 0
    _mm256_storeu_pd(q, _mm256_permute2f128_pd(xy_lo, z_lo, 0x20));
    _mm256_storeu_pd(q + S, _mm256_permute2f128_pd(xy_hi, z_hi, 0x20));
    _mm256_storeu_pd(q + 2 * S, _mm256_permute2f128_pd(xy_lo, z_lo, 0x31));
    _mm256_storeu_pd(q + 3 * S, _mm256_permute2f128_pd(xy_hi, z_hi, 0x31));
}
// pair::spin_arm of one pair on its (x, y, z, 0) spins: R_i w_i + R_j w_j
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d arm(const double* __restrict rad, const double* __restrict w,
                                                               std::size_t i, std::size_t j, __m256i m3) noexcept {
    using pair::avx2::Lanes;
    return pair::spin_arm(Lanes(rad[i]), Lanes(load3(w + 3 * i, m3)), Lanes(rad[j]), Lanes(load3(w + 3 * j, m3))).v;
}

// The arrays of the AVX2 and AVX-512 kernels: the particles' (from the chunk's first row, row0, from which the
// packed pairs' rows and partners count: PackedLists), the packed pairs' and the buffer's. The springs go in old
// and come out new, in place (rotated, incremented, put on the limit by the passes); the scratch holds the
// normals and overlaps (first passes) and the sliding pairs' inputs (for pass C).
struct KernelArrays {
    const double* __restrict x;
    const double* __restrict v;
    const double* __restrict w;
    const double* __restrict rad;
    const std::uint8_t* __restrict B_r;
    const index_t* __restrict B_j;
    Columns P_s;
    double* __restrict B_o;
    Columns S_n, S_t, S_d;
    double* __restrict S_ov;
    double* __restrict S_fmax;
    double* __restrict S_fn;
    index_t* __restrict S_list;
    std::uint8_t* __restrict B_live;
};
[[gnu::always_inline]] inline KernelArrays kernel_arrays(const PairArrays& a, PairBuffer& buf) noexcept {
    const std::size_t row0 = buf.row0();
    return {a.x[0].data() + 3 * row0,
            a.v[0].data() + 3 * row0,
            a.w[0].data() + 3 * row0,
            a.rad + row0,
            buf.r(),
            buf.j(),
            Columns{buf.spring(0), buf.spring(1), buf.spring(2)},
            buf.out(),
            columns(buf, PairBuffer::Snx, PairBuffer::Sny, PairBuffer::Snz),
            columns(buf, PairBuffer::Stx, PairBuffer::Sty, PairBuffer::Stz),
            columns(buf, PairBuffer::Sdx, PairBuffer::Sdy, PairBuffer::Sdz),
            buf[PairBuffer::Sov],
            buf[PairBuffer::Sfmax],
            buf[PairBuffer::Sfn],
            buf.sliding(),
            buf.live()};
}
// What the AVX2 and AVX-512 kernels take in lanes V once per chunk: their arrays, the box's minimum image and the
// law's constants.
template <class V>
struct KernelInputs {
    KernelArrays k;
    pair::simd::MinimumImage<V> image;
    pair::Constants<V> law;
};
template <class V>
[[gnu::always_inline]] inline KernelInputs<V> kernel_inputs(const PairParams& p, const PairArrays& a,
                                                            PairBuffer& buf) noexcept {
    return {kernel_arrays(a, buf), {p.half_L, p.L}, p.law.as<V>()};
}
// Pass C of the AVX2 and AVX-512 kernels: the sliding side of the ns pairs listed in buf.sliding() (their inputs
// kept in the S fields by pass B), four at a time (padded with copies of the last); their springs, forces and c
// overwrite what pass B wrote.
template <SlidingRule R>
[[gnu::target("avx2"), gnu::always_inline]] inline void slide_pass(const pair::Constants<pair::avx2::Lanes>& law,
                                                                   PairBuffer& buf, std::size_t ns) noexcept {
    using pair::Vec3;
    using pair::avx2::Lanes;
    const Columns P_s{buf.spring(0), buf.spring(1), buf.spring(2)};
    double* __restrict B_o = buf.out();
    constexpr std::size_t S = PairBuffer::out_stride;
    const Columns S_n = columns(buf, PairBuffer::Snx, PairBuffer::Sny, PairBuffer::Snz);
    const Columns S_t = columns(buf, PairBuffer::Stx, PairBuffer::Sty, PairBuffer::Stz);
    const Columns S_d = columns(buf, PairBuffer::Sdx, PairBuffer::Sdy, PairBuffer::Sdz);
    double* __restrict S_fmax = buf[PairBuffer::Sfmax];
    double* __restrict S_fn = buf[PairBuffer::Sfn];
    index_t* __restrict S_list = buf.sliding();
    for (std::size_t m = ns; ns > 0 && m % 4 != 0; ++m) S_list[m] = S_list[ns - 1];
    for (std::size_t m = 0; m < ns; m += 4) {
        const index_t* l = S_list + m;
        const pair::Slide<Lanes> s = pair::slide<R>(law, at3(S_t, l), at3(S_d, l), Lanes(at(S_fmax, l)));
        const pair::Force<Lanes> total = pair::total(Lanes(at(S_fn, l)), at3(S_n, l), s.force);
        alignas(32) double out[9][4];
        const Vec3<Lanes>* res[3] = {&s.delta, &total.F, &total.C};
        for (int q = 0; q < 3; ++q) {
            _mm256_store_pd(out[3 * q], res[q]->x.v);
            _mm256_store_pd(out[3 * q + 1], res[q]->y.v);
            _mm256_store_pd(out[3 * q + 2], res[q]->z.v);
        }
        for (std::size_t e = 0; e < 4; ++e) {
            const index_t c = l[e];
            P_s.x[c] = out[0][e];
            P_s.y[c] = out[1][e];
            P_s.z[c] = out[2][e];
            for (std::size_t d = 0; d < 3; ++d) {
                B_o[S * c + d] = out[3 + d][e];
                B_o[S * c + 4 + d] = out[6 + d][e];
            }
        }
    }
}

// Pass 2 with AVX2, four pairs at a time: the contact law (pair/law.hpp) on four-lane vectors
// (pair/lanes_avx2.hpp). The particles' positions, velocities and spins come in as one masked 256-bit load per
// particle and are transposed (the compiled loop spends most of its time on one scalar load and insert per
// double). The law's steps run in three passes: the normal and the rotated spring (the chain of two square
// roots and two divisions; a short loop body lets more pairs' chains overlap), then the rest with the sticking
// side, then the sliding side for only the pairs that slide (~13 %). The same operations on the same values
// as the plain loop, so the same bits. The packed pairs are padded to a multiple of 8 (pad_packed): no remainder.
template <SlidingRule R>
[[gnu::target("avx2"), gnu::always_inline]] inline double pair_kernel_avx2_body(const PairParams& p, const PairArrays& a,
                                                                                PairBuffer& buf, std::size_t n) noexcept {
    using pair::Vec3;
    using pair::avx2::Lanes;
    const auto [k, image, law] = kernel_inputs<Lanes>(p, a, buf);
    constexpr std::size_t S = PairBuffer::out_stride;
    const __m256i m3 = _mm256_setr_epi64x(-1, -1, -1, 0);
    std::size_t ns = 0;
    const std::size_t n_pad = padded(n);  // the caller filled the padding (pad_packed)
    __m256d h_max = _mm256_setzero_pd();
    // Pass A: the normal and overlap, and the spring carried into the tangent plane.
    for (std::size_t c = 0; c < n_pad; c += 4) {
        const std::size_t i0 = k.B_r[c], i1 = k.B_r[c + 1], i2 = k.B_r[c + 2], i3 = k.B_r[c + 3];
        const std::size_t j0 = k.B_j[c], j1 = k.B_j[c + 1], j2 = k.B_j[c + 2], j3 = k.B_j[c + 3];
        Vec3<Lanes> r = transpose3(
            sub(load3(k.x + 3 * i0, m3), load3(k.x + 3 * j0, m3)), sub(load3(k.x + 3 * i1, m3), load3(k.x + 3 * j1, m3)),
            sub(load3(k.x + 3 * i2, m3), load3(k.x + 3 * j2, m3)), sub(load3(k.x + 3 * i3, m3), load3(k.x + 3 * j3, m3)));
        r.x = image(r.x);
        r.y = image(r.y);
        const Lanes Ri = _mm256_setr_pd(k.rad[i0], k.rad[i1], k.rad[i2], k.rad[i3]);
        const Lanes Rj = _mm256_setr_pd(k.rad[j0], k.rad[j1], k.rad[j2], k.rad[j3]);
        const pair::Normal<Lanes> g = pair::normal_of(r, Ri, Rj);
        const Lanes R_ij = Ri + Rj;
        const pair::avx2::Mask touches = pair::dot(r, r) < R_ij * R_ij;  // as the packing's test
        std::memcpy(k.B_live + c, &mask_bytes4[bits(touches)], 4);
        store_v3(k.S_n, c, g.n);
        _mm256_storeu_pd(k.S_ov + c, g.overlap.v);
        store_v3(k.P_s, c, pair::rotate_spring(load_v3(k.P_s, c), g.n));
        // overlap > h_max ? overlap : h_max, as std::max(h_max, overlap), over the touching pairs (h_max >= 0)
        h_max = _mm256_max_pd(_mm256_and_pd(g.overlap.v, touches.m), h_max);
    }
    // Pass B: the tangential velocity, the normal force, the increment and the Coulomb test, the sticking side.
    for (std::size_t c = 0; c < n_pad; c += 4) {
        const std::size_t i0 = k.B_r[c], i1 = k.B_r[c + 1], i2 = k.B_r[c + 2], i3 = k.B_r[c + 3];
        const std::size_t j0 = k.B_j[c], j1 = k.B_j[c + 1], j2 = k.B_j[c + 2], j3 = k.B_j[c + 3];
        const Vec3<Lanes> vij = transpose3(
            sub(load3(k.v + 3 * i0, m3), load3(k.v + 3 * j0, m3)), sub(load3(k.v + 3 * i1, m3), load3(k.v + 3 * j1, m3)),
            sub(load3(k.v + 3 * i2, m3), load3(k.v + 3 * j2, m3)), sub(load3(k.v + 3 * i3, m3), load3(k.v + 3 * j3, m3)));
        const Vec3<Lanes> spin = transpose3(arm(k.rad, k.w, i0, j0, m3), arm(k.rad, k.w, i1, j1, m3),
                                            arm(k.rad, k.w, i2, j2, m3), arm(k.rad, k.w, i3, j3, m3));
        const Vec3<Lanes> nrm = load_v3(k.S_n, c);
        const pair::Motion<Lanes> m = pair::motion_of(vij, spin, nrm);
        const Lanes f_n = pair::normal_force(law, Lanes(_mm256_loadu_pd(k.S_ov + c)), m.v_n);
        const auto t = pair::trial<R>(law, load_v3(k.P_s, c), m.v_t, f_n);
        // The pairs that slide (or are NaN) are finished in a last pass: their inputs to the sliding side are kept
        // and their places listed, and the results written here overwritten there.
        if (const unsigned slide = ~bits(t.stick) & 0xFu; slide != 0) {
            store_v3(k.S_t, c, m.v_t);
            store_v3(k.S_d, c, t.delta);
            _mm256_storeu_pd(k.S_fmax + c, t.f_max.v);
            _mm256_storeu_pd(k.S_fn + c, f_n.v);
            for (unsigned b = slide; b != 0; b &= b - 1) k.S_list[ns++] = static_cast<index_t>(c + std::countr_zero(b));
        }
        store_v3(k.P_s, c, t.delta);
        const pair::Force<Lanes> total = pair::total(f_n, nrm, pair::spring_force(law, t.delta));
        store_rows(k.B_o + S * c, total.F);
        store_rows(k.B_o + S * c + 4, total.C);
    }
    // Pass C over the sliding pairs: the sliding side.
    slide_pass<R>(law, buf, ns);
    alignas(32) double hm[4];
    _mm256_store_pd(hm, h_max);
    return std::max(std::max(hm[0], hm[1]), std::max(hm[2], hm[3]));
}
// One function per rule (each flattened on its own, so that neither shares registers with the other's body).
template <SlidingRule R>
[[gnu::target("avx2"), gnu::flatten, gnu::noinline]] double pair_kernel_avx2_rule(const PairParams& p, const PairArrays& a,
                                                                                  PairBuffer& buf, std::size_t n) noexcept {
    return pair_kernel_avx2_body<R>(p, a, buf, n);
}
double pair_kernel_avx2(const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    return p.rule == SlidingRule::paper ? pair_kernel_avx2_rule<SlidingRule::paper>(p, a, buf, n)
                                        : pair_kernel_avx2_rule<SlidingRule::linear_history>(p, a, buf, n);
}
// The same compiled with AVX-512VL: 32 vector registers instead of 16 (the AVX2 form spills), the same 256-bit
// operations, so the same results.
template <SlidingRule R>
[[gnu::target("avx2,avx512f,avx512vl,avx512dq"), gnu::flatten, gnu::noinline]] double pair_kernel_avx512vl_rule(
    const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    return pair_kernel_avx2_body<R>(p, a, buf, n);
}
double pair_kernel_avx512vl(const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    return p.rule == SlidingRule::paper ? pair_kernel_avx512vl_rule<SlidingRule::paper>(p, a, buf, n)
                                        : pair_kernel_avx512vl_rule<SlidingRule::linear_history>(p, a, buf, n);
}

// The same law on eight-lane AVX-512 vectors (pair/lanes_avx512.hpp), eight pairs at a time in passes A and B: the
// rows of eight pairs, (x, y, z, 0) each as in the AVX2 form, are transposed into x, y, z vectors of eight lanes;
// the radii come by gathers; the results go out as one 512-bit row per pair. Pass C (about one pair in eight
// slides) is the AVX2 form's. The same operations on the same values, so the same bits.
#define GOUGE_DEM_AVX512_TARGET gnu::target("avx2,avx512f,avx512vl,avx512dq")
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() (a self-initialised variable) as the unused pass-through
// operand of their unmasked forms, which -W(maybe-)uninitialized reports at every inlined use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
// Eight (x, y, z, 0) rows into x, y, z vectors of eight lanes.
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline pair::Vec3<pair::avx512::Lanes> transpose8(
    const __m256d* r) noexcept {
    const __m512d r01 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[0]), r[1], 1);  // x0 y0 z0 . x1 y1 z1 .
    const __m512d r23 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[2]), r[3], 1);
    const __m512d r45 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[4]), r[5], 1);
    const __m512d r67 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[6]), r[7], 1);
    const __m512d lo0 = _mm512_unpacklo_pd(r01, r23);  // x0 x2 z0 z2 x1 x3 z1 z3
    const __m512d hi0 = _mm512_unpackhi_pd(r01, r23);  // y0 y2 . . y1 y3 . .
    const __m512d lo1 = _mm512_unpacklo_pd(r45, r67);  // x4 x6 z4 z6 x5 x7 z5 z7
    const __m512d hi1 = _mm512_unpackhi_pd(r45, r67);
    const __m512i xy = _mm512_setr_epi64(0, 4, 1, 5, 8, 12, 9, 13);
    const __m512i zz = _mm512_setr_epi64(2, 6, 3, 7, 10, 14, 11, 15);
    return {_mm512_permutex2var_pd(lo0, xy, lo1), _mm512_permutex2var_pd(hi0, xy, hi1),
            _mm512_permutex2var_pd(lo0, zz, lo1)};
}
// One quantity of eight pairs as the (x, y, z, 0) rows of pairs (0 | 2), (4 | 6), (1 | 3), (5 | 7).
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline void rows8(const pair::Vec3<pair::avx512::Lanes>& u,
                                                                  __m512d* out) noexcept {
    const __m512d zero = _mm512_setzero_pd();
    const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), odd = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    const __m512d a = _mm512_unpacklo_pd(u.x.v, u.y.v);  // x0 y0 x2 y2 x4 y4 x6 y6
    const __m512d b = _mm512_unpackhi_pd(u.x.v, u.y.v);  // x1 y1 x3 y3 ...
    const __m512d c = _mm512_unpacklo_pd(u.z.v, zero);   // z0 0 z2 0 ...
    const __m512d d = _mm512_unpackhi_pd(u.z.v, zero);   // z1 0 z3 0 ...
    out[0] = _mm512_permutex2var_pd(a, even, c);
    out[1] = _mm512_permutex2var_pd(a, odd, c);
    out[2] = _mm512_permutex2var_pd(b, even, d);
    out[3] = _mm512_permutex2var_pd(b, odd, d);
}
// Eight pairs' force F and c C as eight rows (Fx, Fy, Fz, 0, Cx, Cy, Cz, 0) at q, q + S, ... (S = out_stride = 8).
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline void store_rows8(double* __restrict q,
                                                                        const pair::Vec3<pair::avx512::Lanes>& F,
                                                                        const pair::Vec3<pair::avx512::Lanes>& C) noexcept {
    static_assert(PairBuffer::out_stride == 8, "one 512-bit row per pair");
    __m512d f[4], t[4];
    rows8(F, f);
    rows8(C, t);
    constexpr std::size_t S = PairBuffer::out_stride;
    constexpr std::size_t first[4] = {0, 4, 1, 5};  // the pair of each row vector's low half (the high half's is + 2)
    for (std::size_t h = 0; h < 4; ++h) {
        _mm512_storeu_pd(q + S * first[h], _mm512_shuffle_f64x2(f[h], t[h], 0x44));
        _mm512_storeu_pd(q + S * (first[h] + 2), _mm512_shuffle_f64x2(f[h], t[h], 0xEE));
    }
}
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline pair::Vec3<pair::avx512::Lanes> load_v8(Columns f,
                                                                                               std::size_t c) noexcept {
    return {_mm512_loadu_pd(f.x + c), _mm512_loadu_pd(f.y + c), _mm512_loadu_pd(f.z + c)};
}
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline void store_v8(Columns f, std::size_t c,
                                                                     const pair::Vec3<pair::avx512::Lanes>& u) noexcept {
    _mm512_storeu_pd(f.x + c, u.x.v);
    _mm512_storeu_pd(f.y + c, u.y.v);
    _mm512_storeu_pd(f.z + c, u.z.v);
}
template <SlidingRule R>
[[GOUGE_DEM_AVX512_TARGET, gnu::always_inline]] inline double pair_kernel_avx512_body(const PairParams& p,
                                                                                      const PairArrays& a, PairBuffer& buf,
                                                                                      std::size_t n) noexcept {
    using pair::Vec3;
    using L8 = pair::avx512::Lanes;
    const auto [k, image, law] = kernel_inputs<L8>(p, a, buf);
    constexpr std::size_t S = PairBuffer::out_stride;
    const __m256i m3 = _mm256_setr_epi64x(-1, -1, -1, 0);
    std::size_t ns = 0;
    const std::size_t n_pad = padded(n);  // the caller filled the padding (pad_packed): whole vectors of eight
    __m512d h_max = _mm512_setzero_pd();
    // Pass A: the normal and overlap, and the spring carried into the tangent plane.
    for (std::size_t c = 0; c < n_pad; c += 8) {
        __m256d rows[8];
        for (std::size_t e = 0; e < 8; ++e)
            rows[e] = sub(load3(k.x + 3 * std::size_t{k.B_r[c + e]}, m3), load3(k.x + 3 * std::size_t{k.B_j[c + e]}, m3));
        Vec3<L8> r = transpose8(rows);
        r.x = image(r.x);
        r.y = image(r.y);
        const __m256i ii = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(k.B_r + c)));
        const __m256i jj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(k.B_j + c));
        const L8 Ri = _mm512_i32gather_pd(ii, k.rad, 8);
        const L8 Rj = _mm512_i32gather_pd(jj, k.rad, 8);
        const pair::Normal<L8> g = pair::normal_of(r, Ri, Rj);
        const L8 R_ij = Ri + Rj;
        const pair::avx512::Mask touches = pair::dot(r, r) < R_ij * R_ij;  // as the packing's test
        std::memcpy(k.B_live + c, &mask_bytes8[touches.m], 8);
        store_v8(k.S_n, c, g.n);
        _mm512_storeu_pd(k.S_ov + c, g.overlap.v);
        // overlap > h_max ? overlap : h_max, as std::max(h_max, overlap), over the touching pairs
        h_max = _mm512_mask_max_pd(h_max, touches.m, g.overlap.v, h_max);
    }
    // Pass A': the spring carried into the tangent plane (its own short loop: the chains of two square roots
    // and two divisions per pair, one in each pass, overlap across more iterations than in one long body).
    for (std::size_t c = 0; c < n_pad; c += 8) store_v8(k.P_s, c, pair::rotate_spring(load_v8(k.P_s, c), load_v8(k.S_n, c)));
    // Pass B: the relative motion (v_n into Sfn, v_t into St: the inputs of the next pass, and of pass C).
    for (std::size_t c = 0; c < n_pad; c += 8) {
        __m256d dv[8], arms[8];
        for (std::size_t e = 0; e < 8; ++e) {
            const std::size_t i = k.B_r[c + e], j = k.B_j[c + e];
            dv[e] = sub(load3(k.v + 3 * i, m3), load3(k.v + 3 * j, m3));
            arms[e] = arm(k.rad, k.w, i, j, m3);
        }
        const pair::Motion<L8> m = pair::motion_of(transpose8(dv), transpose8(arms), load_v8(k.S_n, c));
        _mm512_storeu_pd(k.S_fn + c, m.v_n.v);
        store_v8(k.S_t, c, m.v_t);
    }
    // Pass B': the normal force (over v_n in Sfn), the increment and the Coulomb test, the sticking side.
    for (std::size_t c = 0; c < n_pad; c += 8) {
        const Vec3<L8> nrm = load_v8(k.S_n, c);
        const Vec3<L8> v_t = load_v8(k.S_t, c);
        const L8 f_n = pair::normal_force(law, L8(_mm512_loadu_pd(k.S_ov + c)), L8(_mm512_loadu_pd(k.S_fn + c)));
        _mm512_storeu_pd(k.S_fn + c, f_n.v);
        const auto t = pair::trial<R>(law, load_v8(k.P_s, c), v_t, f_n);
        // the pairs that slide (or are NaN): inputs kept and places listed for pass C, which overwrites their results
        if (const unsigned slide = ~bits(t.stick) & 0xFFu; slide != 0) {
            store_v8(k.S_d, c, t.delta);
            _mm512_storeu_pd(k.S_fmax + c, t.f_max.v);
            for (unsigned b = slide; b != 0; b &= b - 1) k.S_list[ns++] = static_cast<index_t>(c + std::countr_zero(b));
        }
        store_v8(k.P_s, c, t.delta);
        const pair::Force<L8> total = pair::total(f_n, nrm, pair::spring_force(law, t.delta));
        store_rows8(k.B_o + S * c, total.F, total.C);
    }
    slide_pass<R>(p.law.as<pair::avx2::Lanes>(), buf, ns);
    return _mm512_reduce_max_pd(h_max);
}
template <SlidingRule R>
[[GOUGE_DEM_AVX512_TARGET, gnu::flatten, gnu::noinline]] double pair_kernel_avx512_rule(const PairParams& p,
                                                                                        const PairArrays& a, PairBuffer& buf,
                                                                                        std::size_t n) noexcept {
    return pair_kernel_avx512_body<R>(p, a, buf, n);
}
double pair_kernel_avx512(const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    return p.rule == SlidingRule::paper ? pair_kernel_avx512_rule<SlidingRule::paper>(p, a, buf, n)
                                        : pair_kernel_avx512_rule<SlidingRule::linear_history>(p, a, buf, n);
}
#pragma GCC diagnostic pop
#undef GOUGE_DEM_AVX512_TARGET
#endif

std::span<const KernelVariant> kernel_variants() noexcept {
    static const KernelVariant all[] = {
        {"plain", &pair_kernel_plain, true},
#if GOUGE_DEM_AVX2
        {"avx2", &pair_kernel_avx2, __builtin_cpu_supports("avx2") != 0},
        {"avx512vl", &pair_kernel_avx512vl,
         __builtin_cpu_supports("avx512vl") != 0 && __builtin_cpu_supports("avx512dq") != 0},
        {"avx512", &pair_kernel_avx512,
         __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0 &&
             __builtin_cpu_supports("avx512dq") != 0},
#endif
    };
    return all;
}

// Pass 2: the last variant of kernel_variants() that the CPU runs (the widest), picked once.
double pair_kernel(const PairParams& p, const PairArrays& a, PairBuffer& buf, std::size_t n) noexcept {
    static const Kernel pick = [] {
        Kernel k = nullptr;
        for (const KernelVariant& v : kernel_variants())
            if (v.supported) k = v.kernel;
        return k;
    }();
    return pick(p, a, buf, n);
}

// Two doubles as one vector (GCC's vector extension: SSE2 on x86-64, a pair of scalars where there is none);
// +, - act lane by lane, the same IEEE operation as on each double.
using Lanes2 = double __attribute__((vector_size(16)));
using Bits2 = std::uint64_t __attribute__((vector_size(16)));
[[gnu::always_inline]] inline Lanes2 load2(const double* q) noexcept {
    Lanes2 u;
    std::memcpy(&u, q, sizeof u);
    return u;
}
[[gnu::always_inline]] inline void store2(double* q, Lanes2 u) noexcept { std::memcpy(q, &u, sizeof u); }
// u where m is all ones, +0.0 where it is zero
[[gnu::always_inline]] inline Lanes2 keep2(Lanes2 u, Bits2 m) noexcept {
    return reinterpret_cast<Lanes2>(reinterpret_cast<Bits2>(u) & m);
}

template <bool Defer>
double pair_chunk(const PairParams& p, const PairArrays& a, std::size_t i0, std::size_t i1, PairBuffer& buf,
                  [[maybe_unused]] const Ownership& own, [[maybe_unused]] DeferredPairs& out) {
    const std::size_t n = gather(p, a, i0, i1, buf);
    const double h_max = pair_kernel(p, a, buf, n);
    const double* __restrict B_o = buf.out();
    constexpr std::size_t S = PairBuffer::out_stride;
    const index_t* __restrict B_j = buf.j();
    const std::uint8_t* __restrict B_r = buf.r();
    const index_t* __restrict B_k = buf.k();
    double* __restrict P_sx = buf.spring(0);
    double* __restrict P_sy = buf.spring(1);
    double* __restrict P_sz = buf.spring(2);
    double* __restrict fr = a.f[0].data() + 3 * i0;  // the packed pairs' rows and partners count from i0
    double* __restrict tqr = a.tq[0].data() + 3 * i0;
    // Rows start from zero (no earlier chunk reaches them: partners j > i); then the packed pairs in order. The
    // rows [keep_lo, keep_hi) are another thread's (empty rows: it zeroes them itself).
    const std::size_t z1 = std::clamp<std::size_t>(own.keep_lo, i0, i1), z2 = std::clamp<std::size_t>(own.keep_hi, z1, i1);
    for (std::size_t q = 0; q < 3 * (z1 - i0); ++q) fr[q] = tqr[q] = 0.0;
    for (std::size_t q = 3 * (z2 - i0); q < 3 * (i1 - i0); ++q) fr[q] = tqr[q] = 0.0;
    // Row i's sums are carried in registers along its packed pairs (consecutive) and stored after each: the
    // running sum starts from +0.0 at a row's first pair, which is what f[i], tq[i] hold then, so the
    // operations are those of f[i] += F (and nothing else touches f[i] while its row is visited). Each triple
    // is added as two two-lane vectors, (x, y) and (z, unused), the same IEEE operation in each lane.
    Lanes2 sF{}, sFz{}, sC{}, sCz{};
    std::size_t prev = ~std::size_t{0};
    const std::uint8_t* __restrict B_live = buf.live();
    bool stopped = false;
    for (std::size_t c = 0; c < n; ++c) {
        if (B_live[c] == 0) [[unlikely]] {
            // it stopped touching since the packing: left out as a packing now would; it forgets its spring, and
            // the chunk is packed again at its next pass
            P_sx[c] = P_sy[c] = P_sz[c] = 0.0;
            a.touching[B_k[c]] = 0;
            stopped = true;
            continue;
        }
        const double* o = B_o + S * c;
        const Lanes2 F = load2(o), Fz = load2(o + 2), C = load2(o + 4), Cz = load2(o + 6);
        const std::size_t i = B_r[c], j = B_j[c];                             // from i0
        const std::uint64_t m = std::uint64_t{0} - std::uint64_t{i == prev};  // all ones, or zero: start from +0.0
        const Bits2 same{m, m};  // (computed, not branched on: rows change every second pair or so)
        prev = i;
        sF = keep2(sF, same) + F;
        sFz = keep2(sFz, same) + Fz;
        sC = keep2(sC, same) + C;
        sCz = keep2(sCz, same) + Cz;
        store2(fr + 3 * i, sF);
        fr[3 * i + 2] = sFz[0];
        store2(tqr + 3 * i, sC);
        tqr[3 * i + 2] = sCz[0];
        if (Defer && own.foreign(static_cast<index_t>(i0 + j))) {
            // j is another thread's: its share goes to `out`, in this visiting order, for its owner to apply
            DeferredPairs::Entry& e = *out.push();
            e.F[0] = o[0];
            e.F[1] = o[1];
            e.F[2] = o[2];
            e.C[0] = o[4];
            e.C[1] = o[5];
            e.C[2] = o[6];
            e.j = static_cast<index_t>(i0 + j);
        } else {
            store2(fr + 3 * j, load2(fr + 3 * j) - F);
            fr[3 * j + 2] -= o[2];
            store2(tqr + 3 * j, load2(tqr + 3 * j) + C);
            tqr[3 * j + 2] += o[6];
        }
    }
    if (stopped) a.packed.n[i0 / chunk_rows] |= PackedLists::dirty;
    return h_max;
}

// The contributions another thread deferred to the particles [j0, j1) of this thread's block (see
// detail::DeferredPairs), in the order they were computed: f[j] -= F, tq[j] += c, as in the direct scatter.
void apply_deferred(const detail::DeferredPairs& d, std::size_t j0, std::size_t j1, Eigen::Vector3d* fo_,
                    Eigen::Vector3d* to_) noexcept {
    double* __restrict f = fo_[0].data();
    double* __restrict tq = to_[0].data();
    for (const detail::DeferredPairs::Entry& e : d) {
        const std::size_t j = e.j;
        if (j < j0 || j >= j1) continue;
        f[3 * j] -= e.F[0];
        f[3 * j + 1] -= e.F[1];
        f[3 * j + 2] -= e.F[2];
        tq[3 * j] += e.C[0];
        tq[3 * j + 1] += e.C[1];
        tq[3 * j + 2] += e.C[2];
    }
}

template double pair_chunk<false>(const PairParams&, const PairArrays&, std::size_t, std::size_t, PairBuffer&,
                                  const Ownership&, DeferredPairs&);
template double pair_chunk<true>(const PairParams&, const PairArrays&, std::size_t, std::size_t, PairBuffer&,
                                 const Ownership&, DeferredPairs&);

}  // namespace gouge::dem::detail
