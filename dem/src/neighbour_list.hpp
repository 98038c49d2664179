// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the neighbour list. A cell list (cells >= 2 R_max + skin) gives a half
// Verlet list in CSR form: row i holds the partners j > i within R_i + R_j + skin, sorted ascending; pair k =
// (pi[k], pj[k]). Wall-wall pairs are left out. The list is rebuilt when anything (a grain or the top wall) moved
// more than skin/2 since the last rebuild (then no two particles approached by more than one skin), so it holds
// every touching pair: the skin changes the cost, never the trajectory. The contact store's history is carried
// to the new list at each rebuild (contact_store.hpp).
#pragma once

#include <gouge/dem/box.hpp>

#include "contact_store.hpp"
#include "parallel/lines.hpp"
#include "particles.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gouge::dem::detail {

struct NeighbourList {
    alignas(64) LineVector<index_t> row_start;  ///< row i's pairs are [row_start[i], row_start[i + 1])
    LineVector<index_t> pi, pj;
    /// Positions at the last rebuild, rounded to float (x, y, z per particle: half the memory of doubles in the
    /// drift, which streams them every step), and the limit on squared displacements that allows for the rounding.
    LineVector<float> x_build;
    double rebuild_limit2 = 0.0;
    std::int64_t rebuilds = 0;

    /// The list for the particles' current positions, with the store's history carried over by partner index;
    /// then the store's packed lists anew, x_build and the rebuild limit. Throws PhysicsFailure (naming `step`) on
    /// non-finite positions or grains spread over more than 1e7 d. Parallel over rows on the OpenMP threads.
    void rebuild(const Particles& P, const PeriodicBox& box, double skin, std::int64_t step, ContactStore& store);

    /// x_build from positions `at`, and rebuild_limit2. A grain at r has moved |r - x_b| <= |r - fl(x_b)| +
    /// |x_b - fl(x_b)| since the rebuild, and each component of x_b - fl(x_b) is at most 2^-24 |x_b| (round to
    /// nearest); so a rebuild when |r - fl(x_b)| exceeds skin/2 - sqrt(3) 2^-24 max|x_b| keeps every grain within
    /// skin/2 of where the list was made. The margin is ~1e-6 d for a box of tens of d.
    template <class A>
    void set_x_build(const std::vector<Eigen::Vector3d, A>& at, double skin) {
        x_build.resize(3 * at.size());
        double big = 0.0;
        for (std::size_t p = 0; p < at.size(); ++p)
            for (int c = 0; c < 3; ++c) {
                x_build[3 * p + c] = static_cast<float>(at[p][c]);
                big = std::max(big, std::abs(static_cast<double>(x_build[3 * p + c])));
            }
        set_rebuild_limit(big, skin);
    }
    void set_rebuild_limit(double big, double skin) noexcept;

private:
    // Scratch of rebuild(): cells, per-thread rows, the previous list for carrying the history.
    std::vector<index_t> cell_start_, cell_items_, cell_of_, counts_;
    std::vector<std::vector<index_t>> rebuild_rows_;
    LineVector<index_t> old_row_start_, old_pj_;
};

}  // namespace gouge::dem::detail
