// SPDX-License-Identifier: MIT
// The neighbour list's rebuild: cells, one pass over each particle's cell stencil, the history carried over.
// See neighbour_list.hpp.
#include "neighbour_list.hpp"

#include <gouge/dem/errors.hpp>

#include "parallel/schedule.hpp"

#include <algorithm>
#include <limits>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gouge::dem::detail {

using Eigen::Vector3d;

void NeighbourList::rebuild(const Particles& P, const PeriodicBox& box, double skin, std::int64_t step,
                            ContactStore& store) {
    const double cut_min = 2.0 * wall_radius + skin;  // largest R_i + R_j + skin
    const double L = box.L;
    const auto ncx = static_cast<std::size_t>(std::max(1.0, std::floor(L / cut_min)));
    double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
    for (std::size_t p = 0; p < P.n_total; ++p) {
        z_min = std::min(z_min, P.x[p].z());
        z_max = std::max(z_max, P.x[p].z());
    }
    if (!std::isfinite(z_min) || !std::isfinite(z_max))
        throw PhysicsFailure("step " + std::to_string(step) +
                             ": non-finite particle position; likely cause: time step dt too large for k/m");
    const double z_span = z_max - z_min;
    if (z_span > 1e7)
        throw PhysicsFailure("step " + std::to_string(step) + ": grains spread over " + std::to_string(z_span) +
                             " d in z; likely cause: blow-up (dt too large for k/m, or P/V too high)");
    // Cells at least cut_min tall; at most ~one cell per particle in z (an open system whose grains fly
    // apart would otherwise allocate a huge empty grid; taller cells are still correct).
    const auto ncz = std::min(P.n_total + 1, static_cast<std::size_t>(std::max(1.0, std::floor(z_span / cut_min))));
    const double cx = L / static_cast<double>(ncx), cz = std::max(z_span, 1e-12) / static_cast<double>(ncz);
    const std::size_t ncell = ncx * ncx * ncz;
    cell_of_.resize(P.n_total);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t p = 0; p < P.n_total; ++p) {
        const auto ix = std::min(ncx - 1, static_cast<std::size_t>(P.x[p].x() / cx));
        const auto iy = std::min(ncx - 1, static_cast<std::size_t>(P.x[p].y() / cx));
        const auto iz = std::min(ncz - 1, static_cast<std::size_t>((P.x[p].z() - z_min) / cz));
        cell_of_[p] = static_cast<index_t>((iz * ncx + iy) * ncx + ix);
        ++cell_start_[cell_of_[p] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(P.n_total);
    {
        std::vector<index_t>& fill = counts_;
        fill.assign(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t p = 0; p < P.n_total; ++p) cell_items_[fill[cell_of_[p]]++] = static_cast<index_t>(p);
    }
    // Keep the old list for merging history.
    store.sync_springs(row_start.data(), P.n_total);
    old_row_start_.swap(row_start);
    old_pj_.swap(pj);
    store.keep_old();
    const bool have_old = old_row_start_.size() == P.n_total + 1;

    row_start.assign(P.n_total + 1, 0);
    // Visit the (deduplicated, for grids narrower than 3 cells) stencil of cell c, calling fn(q).
    auto for_stencil = [&](std::size_t p, auto&& fn) {
        const std::size_t c = cell_of_[p];
        const std::size_t ix = c % ncx, iy = (c / ncx) % ncx, iz = c / (ncx * ncx);
        std::size_t xs[3], ys[3];
        std::size_t nxs = 0, nys = 0;
        for (int d = -1; d <= 1; ++d) {
            const std::size_t jx = (ix + ncx + d) % ncx, jy = (iy + ncx + d) % ncx;
            if (std::find(xs, xs + nxs, jx) == xs + nxs) xs[nxs++] = jx;
            if (std::find(ys, ys + nys, jy) == ys + nys) ys[nys++] = jy;
        }
        for (int dz = -1; dz <= 1; ++dz) {
            const auto jz = static_cast<std::ptrdiff_t>(iz) + dz;
            if (jz < 0 || jz >= static_cast<std::ptrdiff_t>(ncz)) continue;
            for (std::size_t a = 0; a < nys; ++a)
                for (std::size_t b = 0; b < nxs; ++b) {
                    const std::size_t cc = (static_cast<std::size_t>(jz) * ncx + ys[a]) * ncx + xs[b];
                    for (index_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) fn(cell_items_[k]);
                }
        }
    };
    auto within = [&](std::size_t p, std::size_t q) {
        if (q <= p || (P.is_wall(p) && P.is_wall(q))) return false;  // half list; walls do not touch walls
        const double s = P.rad[p] + P.rad[q] + skin;
        return box.minimum_image(P.x[p] - P.x[q]).squaredNorm() < s * s;
    };
    // One pass over the stencils: each thread takes a contiguous range of rows and lists their partners in row
    // order in its own buffer, so after the counts_' prefix sum its rows' pairs are one contiguous piece of pj.
#ifdef _OPENMP
    const int most = P.n_total >= static_cast<std::size_t>(parallel_min_particles) ? omp_get_max_threads() : 1;
#else
    const int most = 1;
#endif
    if (rebuild_rows_.size() < static_cast<std::size_t>(most)) rebuild_rows_.resize(static_cast<std::size_t>(most));
#pragma omp parallel num_threads(most) if (most > 1)
    {
#ifdef _OPENMP
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const auto tid = static_cast<std::size_t>(omp_get_thread_num());
#else
        const std::size_t nt = 1, tid = 0;
#endif
        const std::size_t p0 = P.n_total * tid / nt, p1 = P.n_total * (tid + 1) / nt;
        std::vector<index_t>& mine = rebuild_rows_[tid];
        mine.clear();
        for (std::size_t p = p0; p < p1; ++p) {
            const std::size_t before = mine.size();
            for_stencil(p, [&](index_t q) {
                if (within(p, q)) mine.push_back(q);
            });
            row_start[p + 1] = static_cast<index_t>(mine.size() - before);
        }
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t p = 0; p < P.n_total; ++p) row_start[p + 1] += row_start[p];
            const std::size_t n_pairs = row_start[P.n_total];
            pi.resize(n_pairs);
            pj.resize(n_pairs);
            store.resize(n_pairs);
        }  // (implicit barrier)
        std::copy(mine.begin(), mine.end(), pj.begin() + row_start[p0]);
        for (std::size_t p = p0; p < p1; ++p) {
            std::sort(pj.begin() + row_start[p], pj.begin() + row_start[p + 1]);
            // Merge the history of row p (both rows sorted by j).
            index_t o = have_old ? old_row_start_[p] : 0;
            const index_t o_end = have_old ? old_row_start_[p + 1] : 0;
            for (index_t kk = row_start[p]; kk < row_start[p + 1]; ++kk) {
                pi[kk] = static_cast<index_t>(p);
                while (o < o_end && old_pj_[o] < pj[kk]) ++o;
                const bool found = o < o_end && old_pj_[o] == pj[kk];
                store.carry(kk, found, o);
            }
        }
    }
    store.reset_packed_lists(row_start.data(), pj.size(), P.n_total);
    set_x_build(P.x, skin);
    ++rebuilds;
}

void NeighbourList::set_rebuild_limit(double big, double skin) noexcept {
    // 2^-23 rather than 2^-24 |fl(x_b)|: covers |x_b| slightly above |fl(x_b)| and the rounding of this bound
    const double margin = std::sqrt(3.0) * std::ldexp(big, -23);
    const double lim = std::max(0.0, 0.5 * skin - margin);
    rebuild_limit2 = lim * lim;
}

}  // namespace gouge::dem::detail
