// SPDX-License-Identifier: MIT
// The contact store: springs written back from the packed lists, and the packed lists made anew. See
// contact_store.hpp.
#include "contact_store.hpp"

#include <algorithm>

namespace gouge::dem::detail {

using Eigen::Vector3d;

void ContactStore::sync_springs(const index_t* row_start, std::size_t n_total) const noexcept {
    for (std::size_t i0 = 0; i0 < n_total; i0 += chunk_rows) {
        const std::size_t c = i0 / chunk_rows;
        if (c >= packed_n.size() || packed_n[c] == PackedLists::invalid) continue;
        const std::size_t i1 = std::min(n_total, i0 + chunk_rows);
        std::fill(delta.begin() + row_start[i0], delta.begin() + row_start[i1], Vector3d::Zero());
        const std::size_t off = PackedLists::region(packed_k.size(), row_start[i1], c);
        for (std::size_t q = off; q < off + (packed_n[c] & ~PackedLists::dirty); ++q)
            delta[packed_k[q]] = Vector3d(packed_sx[q], packed_sy[q], packed_sz[q]);
    }
}

// (The force loop visits chunk by chunk, rows descending, a row's pairs ascending.)
void ContactStore::reset_packed_lists(const index_t* row_start, std::size_t n_pairs, std::size_t n_total) {
    max_chunk_pairs = 0;
    const std::size_t n_chunks = (n_total + chunk_rows - 1) / chunk_rows;
    packed_k.resize(n_pairs + pad * n_chunks);
    packed_r.resize(packed_k.size());
    packed_j.resize(packed_k.size());
    packed_sx.resize(packed_k.size());
    packed_sy.resize(packed_k.size());
    packed_sz.resize(packed_k.size());
    packed_n.assign(n_chunks, PackedLists::invalid);
    row_offset.resize(n_pairs);
    for (std::size_t i0 = 0; i0 < n_total; i0 += chunk_rows) {
        const std::size_t i1 = std::min(n_total, i0 + chunk_rows);
        max_chunk_pairs = std::max<std::size_t>(max_chunk_pairs, row_start[i1] - row_start[i0]);
        for (std::size_t i = i0; i < i1; ++i)
            std::fill(row_offset.begin() + row_start[i], row_offset.begin() + row_start[i + 1],
                      static_cast<std::uint8_t>(i - i0));
    }
}

}  // namespace gouge::dem::detail
