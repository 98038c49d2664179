// SPDX-License-Identifier: MIT
// The particle arrays: sizes and the inertia terms. See particles.hpp.
#include "particles.hpp"

namespace gouge::dem::detail {

using Eigen::Vector3d;

void Particles::allocate(double m, double dt) {
    n_total = n_grain + n_bottom + n_top;
    v.resize(n_total, Vector3d::Zero());
    w.resize(n_total, Vector3d::Zero());
    f.assign(n_total, Vector3d::Zero());
    tq.assign(n_total, Vector3d::Zero());
    x.resize(n_total, Vector3d::Zero());
    rad.resize(n_total, wall_radius);
    set_inertia(m, dt);
}

void Particles::set_inertia(double m, double dt) {
    inv_inertia.assign(n_total, 0.0);
    for (std::size_t p = 0; p < n_grain; ++p) inv_inertia[p] = 1.0 / (0.4 * m * rad[p] * rad[p]);
    const double h = 0.5 * dt;
    rad3.resize(3 * n_total);
    h_inv_I3.resize(3 * n_total);
    h_inv_I.resize(n_total);
    for (std::size_t p = 0; p < n_total; ++p) h_inv_I[p] = h * inv_inertia[p];
    for (std::size_t q = 0; q < 3 * n_total; ++q) {
        rad3[q] = rad[q / 3];
        h_inv_I3[q] = h * inv_inertia[q / 3];
    }
}

double Particles::kinetic_energy(double m) const noexcept {
    double e = 0.0;
    for (std::size_t p = 0; p < n_grain; ++p) e += 0.5 * m * v[p].squaredNorm() + 0.5 * w[p].squaredNorm() / inv_inertia[p];
    return e;
}

}  // namespace gouge::dem::detail
