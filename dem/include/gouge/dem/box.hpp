// SPDX-License-Identifier: MIT
// Periodic box in x and y (edge L, in units of d), open in z: minimum-image separation and wrapping
// (Hatano 2009, Model section: periodic boundary conditions along x and y; walls bound z).
// Sign convention: separations are d = r_i - r_j, as everywhere in gouge::dem.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace gouge::dem {

/// Box periodic in x and y with edge L; z is not periodic (walls or open space bound it).
struct PeriodicBox {
    double L = 10.0;

    /// Minimum-image form of a separation d = r_i - r_j: each of x, y shifted by a multiple of L into
    /// [-L/2, L/2]. Exact for |d_x|, |d_y| < 1.5 L (positions are wrapped every step, so |d| < L).
    [[nodiscard]] Eigen::Vector3d minimum_image(Eigen::Vector3d d) const noexcept {
        const double half = 0.5 * L;
        if (d.x() > half)
            d.x() -= L;
        else if (d.x() < -half)
            d.x() += L;
        if (d.y() > half)
            d.y() -= L;
        else if (d.y() < -half)
            d.y() += L;
        return d;
    }

    /// Map a coordinate into [0, L).
    [[nodiscard]] double wrap(double c) const noexcept {
        c -= L * std::floor(c / L);
        return c >= L ? 0.0 : c;  // floor rounding can leave c == L for tiny negative inputs
    }

    /// Map a coordinate that is at most one box length outside [0, L) back into it (after a time step).
    [[nodiscard]] double wrap_near(double c) const noexcept {
        if (c >= L)
            c -= L;
        else if (c < 0.0)
            c += L;
        return c >= L ? 0.0 : c;  // c = -tiny + L rounds to L
    }

    [[nodiscard]] Eigen::Vector3d wrap(Eigen::Vector3d r) const noexcept {
        r.x() = wrap(r.x());
        r.y() = wrap(r.y());
        return r;
    }
};

}  // namespace gouge::dem
