// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the pair-force host, three passes over a chunk of neighbour-list rows.
// (1) gather: the touching pairs packed in a fixed order with their old springs (the chunk's packing kept and
// changed in place: the overlap test of its other pairs finds new contacts). (2) kernel: the contact law of
// pair/law.hpp on the packed pairs, without branches (both sides of every test are computed and selected), and
// whether each still touches. (3) scatter: forces and torques into the particles in the engine's fixed summation
// order, leaving out the pairs that stopped touching.
//
// The law is the one that the public ContactLaw (contact.hpp) evaluates; every kernel variant performs the same
// IEEE +, -, ×, ÷, √ in the same order (no FMA contraction: the engine is compiled with -ffp-contract=off), so the
// results are bit-identical to ContactLaw's for every instruction set (SSE2, AVX2, AVX-512).
#pragma once

#include <gouge/dem/box.hpp>
#include <gouge/dem/contact.hpp>

#include "isa.hpp"
#include "parallel/lines.hpp"
#include "particles.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gouge::dem::detail {

/// What the kernels read besides the arrays: the box and the law's constants (packed by the law) and rule.
struct PairParams {
    double half_L, L;
    pair::Constants<double> law;
    SlidingRule rule;
    PairParams(const ContactLaw& contact, const PeriodicBox& b, double dt) noexcept
        : half_L(0.5 * b.L), L(b.L), law(contact.constants(dt)), rule(contact.tangential.rule) {}
};

/// Rows per chunk: the unit of work of the force loop (and of the thread schedule). A chunk's packed pairs
/// (~4 touching pairs per row, 24 doubles each) stay in L1. The blocks of a team are whole chunks, so a chunk is
/// also the step by which rebalance() can move the work between threads: 32 rows are ~1.5 % of the bench layer's
/// work (64 rows: 3 %, so up to 1.5 % of a step lost to imbalance), and one thread is no slower with them (an
/// interleaved A/B of the bench scene, bench/dem_vs_lammps/ab, 32 against 64 rows).
inline constexpr std::size_t chunk_rows = 32;
static_assert(chunk_rows <= 256, "a pair's row within its chunk is stored in a byte (PairArrays::row_offset)");

/// The packed pairs are padded to a multiple of this (the widest vector of doubles, AVX-512).
inline constexpr std::size_t pad = 8;

/// Scratch for the touching pairs of one chunk (one per thread): the kernel's outputs, pair by pair, and the
/// AVX2 kernel's scratch, structure of arrays.
class alignas(64) PairBuffer {  // one cache line of its own per thread (the pointers change per chunk)
public:
    enum Field : std::size_t {
        // scratch of the AVX2 kernel (kernel.cpp): normal and overlap of every pair (from its first pass),
        // inputs of the sliding pairs' last pass; before the kernel, Sdx, Sdy, Sdz hold a repacked chunk's old
        // springs by list position (gather), and Sov its overlap flags (bytes)
        Snx,
        Sny,
        Snz,
        Sov,
        Stx,
        Sty,
        Stz,
        Sdx,
        Sdy,
        Sdz,
        Sfmax,
        Sfn,
        n_fields
    };
    /// Doubles per pair in out(): force x, y, z, unused, c x, y, z, unused (one cache line per pair, so that the
    /// scatter adds each triple as a two-lane and a one-lane operation).
    static constexpr std::size_t out_stride = 8;
    /// Make room for `pairs` packed pairs (allocates only when growing).
    void reserve(std::size_t pairs);
    [[nodiscard]] double* operator[](Field f) noexcept { return data_.data() + f * cap_; }
    /// The kernel's results, out_stride doubles per packed pair: pair c's force on i at out()[out_stride c + 0..2],
    /// its c = -n x F_t at out()[out_stride c + 4..6]. (Its new spring goes to spring(0..2)[c].)
    [[nodiscard]] double* out() noexcept { return out_.data(); }
    [[nodiscard]] Eigen::Vector3d force(std::size_t c) const noexcept {
        return {out_[out_stride * c], out_[out_stride * c + 1], out_[out_stride * c + 2]};
    }
    [[nodiscard]] Eigen::Vector3d arm_cross(std::size_t c) const noexcept {
        return {out_[out_stride * c + 4], out_[out_stride * c + 5], out_[out_stride * c + 6]};
    }
    /// The packed pairs' list indices k, rows r and partners j, both counted from the chunk's first row row0():
    /// the current chunk's region of the engine's persistent packed lists (PackedLists), set by use_packed.
    [[nodiscard]] index_t* k() noexcept { return pk_; }
    [[nodiscard]] std::uint8_t* r() noexcept { return pr_; }
    [[nodiscard]] std::size_t row0() const noexcept { return row0_; }
    [[nodiscard]] index_t* j() noexcept { return pj_; }
    /// The packed pairs' springs (x, y, z components), in the same region: the old ones before the kernel, which
    /// replaces them with the new ones.
    [[nodiscard]] double* spring(std::size_t d) noexcept { return ps_[d]; }
    void use_packed(std::size_t row0, index_t* k, std::uint8_t* r, index_t* j, double* sx, double* sy, double* sz) noexcept {
        row0_ = row0;
        pk_ = k;
        pr_ = r;
        pj_ = j;
        ps_[0] = sx;
        ps_[1] = sy;
        ps_[2] = sz;
    }
    [[nodiscard]] index_t* sliding() noexcept { return s_.data(); }  ///< room for capacity() + pad entries
    /// Per packed pair, written by the kernel: 1 if it touches (|r|^2 < (R_i + R_j)^2, the overlap test of the
    /// packing), else 0 (it stopped touching since its chunk was packed: the scatter skips it).
    [[nodiscard]] std::uint8_t* live() noexcept { return live_.data(); }
    [[nodiscard]] std::size_t capacity() const noexcept { return cap_; }

private:
    std::size_t cap_ = 0;
    LineVector<double> data_;  // (whole lines: the other threads' buffers may be the next heap blocks)
    LineVector<double> out_;
    LineVector<index_t> s_;
    LineVector<std::uint8_t> live_;
    std::size_t row0_ = 0;
    index_t *pk_ = nullptr, *pj_ = nullptr;
    std::uint8_t* pr_ = nullptr;
    double* ps_[3] = {nullptr, nullptr, nullptr};
};

/// The packed touching pairs of every chunk, kept from one force evaluation to the next (owned by the engine,
/// made at each neighbour-list rebuild). Contacts open and close rarely (about one change per step in the bench
/// layer's ~4 000), so a chunk keeps its packing and changes it in place (gather in kernel.cpp): the kernel reads
/// the same k, i, j as a fresh packing of the current overlaps would write.
/// Chunk c (rows [c chunk_rows, ...)) has a region (region()) of k, r, j: room for its listed pairs plus the
/// padding; n[c] the chunk's packed count, or `invalid` (to be packed). A packed pair (i, j) is stored counted from
/// the chunk's first row i0 = c chunk_rows: its row as the byte r = i - i0, its partner as j - i0 (the kernel and
/// the scatter read both every step, from one base pointer per array). The chunk's other listed pairs fill the end
/// of its region (the last m1 - m0 - n entries, behind the padding): their list index k, row r and absolute
/// partner j, so that a pass tests only them for a new contact, the kernel telling whether the packed ones still
/// touch. The contact store's `touching` (PairArrays) says which pairs touched at the last force evaluation.
/// The springs of a packed chunk's touching pairs live here too, in packing order and one array per component
/// (sx, sy, sz), so that the kernel reads them in sequence: for such a chunk they, not PairArrays::delta, are the
/// contact store's springs (the engine writes them back there before anything else reads delta). A chunk without
/// a packing takes its springs from delta when it is packed.
struct PackedLists {
    static constexpr index_t invalid = ~index_t{0};
    /// Set in n[c] (with the count below it) when a packed pair of chunk c stopped touching: its next pass takes
    /// such pairs (touching 0) out of the packing.
    static constexpr index_t dirty = index_t{1} << 30;
    /// Where chunk c (rows [i0, i1), listed pairs [m0, m1)) has its region, of m1 - m0 + pad entries, in lists of
    /// `length` = listed pairs + pad n_chunks entries: from the end, so that the force loop, which visits the
    /// chunks in descending order, reads the packed lists in ascending addresses (one stream per array for the
    /// hardware prefetchers rather than short runs that step backwards).
    [[nodiscard]] static std::size_t region(std::size_t length, std::size_t m1, std::size_t c) noexcept {
        return length - (m1 + pad * (c + 1));
    }
    index_t* k;
    std::uint8_t* r;
    index_t* j;
    index_t* n;
    double* sx;
    double* sy;
    double* sz;
    std::size_t length;  ///< of each list
};

/// Particle and contact-store arrays the force loop reads and writes (raw pointers into the engine's vectors).
struct PairArrays {
    const Eigen::Vector3d* x;
    const Eigen::Vector3d* v;
    const Eigen::Vector3d* w;
    const double* rad;
    const index_t* row_start;
    const index_t* pj;
    const std::uint8_t* row_offset;  ///< pair k's row minus its chunk's first row (read instead of pi each step)
    const Eigen::Vector3d* delta;    ///< springs of the chunks without a packing (see PackedLists)
    std::uint8_t* touching;          ///< contact store: pair touched (1) or not (0) at the last force evaluation
    Eigen::Vector3d* f;              ///< per-particle force
    Eigen::Vector3d* tq;             ///< per-particle c sum (torque / R until the engine's finish pass)
    PackedLists packed;              ///< the chunks' packed pairs of the last evaluation (pair_chunk)
};

/// The pairs of a thread's rows whose partner j is another (later) thread's, with their force and c, in the
/// visiting order (chunks and rows descending, j ascending; so for one partner j in descending i). The thread
/// adds them to its particles i in its own pass, as any pair; the owner of j subtracts / adds them after its own.
class alignas(64) DeferredPairs {  // its own cache line (its count changes per pair)
public:
    struct Entry {
        double F[3];  ///< force on i (j gets -F)
        double C[3];  ///< c = -n x F_t (both get +C)
        index_t j;    ///< the partner (its owner applies the entry)
    };
    /// Room for `pairs` entries (allocates only when growing): the listed pairs of a thread with a foreign partner.
    void reserve(std::size_t pairs) {
        if (pairs > e_.size()) e_.resize(pairs);
    }
    void clear() noexcept { n_ = 0; }
    [[nodiscard]] Entry* push() noexcept { return &e_[n_++]; }
    [[nodiscard]] const Entry* begin() const noexcept { return e_.data(); }
    [[nodiscard]] const Entry* end() const noexcept { return e_.data() + n_; }
    [[nodiscard]] std::size_t size() const noexcept { return n_; }

private:
    LineVector<Entry> e_;
    std::size_t n_ = 0;
};

/// A thread's particles as pair_chunk sees them: its rows' partners j >= j_end are later threads' ("foreign"),
/// except those in [own_lo, own_hi) (the bottom-wall grains, when the first thread owns them); the rows
/// [keep_lo, keep_hi) of its chunks are empty rows of another thread, which zeroes them itself.
struct Ownership {
    index_t j_end = ~index_t{0};
    index_t own_lo = 0, own_hi = 0;
    index_t keep_lo = 0, keep_hi = 0;
    [[nodiscard]] bool foreign(index_t j) const noexcept {
        return j >= j_end && index_t(j - own_lo) >= index_t(own_hi - own_lo);  // unsigned: j outside [own_lo, own_hi)
    }
};

/// Rows [i0, i1) (visited in descending i): row i's pair forces are summed in ascending j from zero into f[i],
/// tq[i], and subtracted from / added to f[j], tq[j] (Newton's third law). Visiting the chunks in descending order
/// gives every particle its row sum first, then its column pairs in descending i. With Defer, the share of a
/// foreign partner j (own.foreign(j)) goes to `out` instead of f[j], tq[j] (appended in visiting order); without,
/// the chunk must have no foreign partner. Returns the largest overlap.
/// Pass 2, the kernel: the contact law on the n packed pairs of `buf` (its rows and partners, their springs),
/// writing force and c to the buffer's out() and the new spring over the old in spring(). Returns the largest
/// overlap.
using Kernel = double (*)(const PairParams&, const PairArrays&, PairBuffer&, std::size_t n) noexcept;
/// The kernel's compiled variants (portable loop, AVX2, AVX-512VL), each with whether this CPU runs it. They give
/// the same bits; the force loop uses the last one the CPU runs.
struct KernelVariant {
    const char* name;
    Kernel kernel;
    bool supported;
};
[[nodiscard]] std::span<const KernelVariant> kernel_variants() noexcept;

template <bool Defer>
double pair_chunk(const PairParams& p, const PairArrays& a, std::size_t i0, std::size_t i1, PairBuffer& buf,
                  const Ownership& own, DeferredPairs& out);

/// The pairs that another thread deferred to the particles [j0, j1) (see DeferredPairs), in the order they were
/// computed: f[j] -= F, tq[j] += c, as in the direct scatter.
void apply_deferred(const DeferredPairs& d, std::size_t j0, std::size_t j1, Eigen::Vector3d* f,
                    Eigen::Vector3d* tq) noexcept;

}  // namespace gouge::dem::detail
