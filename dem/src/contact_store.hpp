// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the contact store, the tangential history of every pair in the
// neighbour list. Entry k belongs to the list's pair k (neighbour_list.hpp); at a rebuild each row's history is
// carried to the new list by partner index, so it survives rebuilds exactly (a forced rebuild leaves the
// trajectory bit-identical). A pair that does not touch has a zero spring.
//
// Between rebuilds the springs of a chunk's touching pairs live with its packed pairs (detail::PackedLists, in
// packing order and one array per component, so that the kernel reads them in sequence); sync_springs() writes
// them back into `delta` before anything else reads it (a rebuild, a checkpoint, Simulation::contacts()).
#pragma once

#include "pair/kernel.hpp"
#include "parallel/lines.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace gouge::dem::detail {

struct ContactStore {
    mutable LineVector<Eigen::Vector3d> delta;  ///< tangential spring of pair k (see sync_springs)
    LineVector<std::uint8_t> touching;          ///< pair k touched at the last force evaluation (1) or not (0)
    std::size_t max_chunk_pairs = 0;            ///< most listed pairs in one chunk of chunk_rows rows
    // The chunks' packed touching pairs, kept between force evaluations (PackedLists; derived, except the springs)
    LineVector<index_t> packed_k, packed_j, packed_n;
    LineVector<std::uint8_t> packed_r;                   ///< rows of the packed pairs minus their chunk's first row
    LineVector<double> packed_sx, packed_sy, packed_sz;  ///< their springs (state: see delta)
    LineVector<std::uint8_t> row_offset;                 ///< pair k's row minus its chunk's first row (derived, not state)
    // The history of the previous list during a rebuild (swapped with delta and touching)
    LineVector<Eigen::Vector3d> old_delta;
    LineVector<std::uint8_t> old_touching;

    /// Writes the springs of the chunks with a packing back into delta (a listed pair that is not packed does not
    /// touch: +0.0), for the list rows row_start of n_total particles. The packings stay valid.
    void sync_springs(const index_t* row_start, std::size_t n_total) const noexcept;
    /// The chunks' packed lists for the list (row_start, n_pairs pairs) to be made at their first pass, and
    /// max_chunk_pairs, row_offset.
    void reset_packed_lists(const index_t* row_start, std::size_t n_pairs, std::size_t n_total);
    /// At a rebuild: the current history becomes the old one, to be carried by carry().
    void keep_old() noexcept {
        old_delta.swap(delta);
        old_touching.swap(touching);
    }
    void resize(std::size_t n_pairs) {
        delta.resize(n_pairs);
        touching.resize(n_pairs);
    }
    /// New pair k gets the history of old pair o if the old list had it (found), else none.
    void carry(std::size_t k, bool found, std::size_t o) noexcept {
        delta[k] = found ? old_delta[o] : Eigen::Vector3d::Zero();
        touching[k] = found ? old_touching[o] : 0;  // invariant: a pair marked not touching has zero delta
    }
    /// The packed lists as the force loop sees them.
    [[nodiscard]] PackedLists packed() noexcept {
        return {packed_k.data(),  packed_r.data(),  packed_j.data(),  packed_n.data(),
                packed_sx.data(), packed_sy.data(), packed_sz.data(), packed_k.size()};
    }
};

}  // namespace gouge::dem::detail
