// SPDX-License-Identifier: MIT
// Periodic box: minimum image across every face and corner, wrapping.
#include <gouge/dem/box.hpp>

#include <catch2/catch.hpp>

using Eigen::Vector3d;
using gouge::dem::PeriodicBox;

TEST_CASE("minimum image across each periodic face and corner", "[box]") {
    const PeriodicBox box{10.0};
    // r_i near one face/corner, r_j near the opposite one; true separation is 0.3 per periodic axis.
    for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy) {
            const Vector3d ri(sx == 0 ? 5.0 : (sx > 0 ? 9.9 : 0.1), sy == 0 ? 5.0 : (sy > 0 ? 9.9 : 0.1), 3.0);
            const Vector3d rj(sx == 0 ? 5.0 : (sx > 0 ? 0.2 : 9.8), sy == 0 ? 5.0 : (sy > 0 ? 0.2 : 9.8), 3.4);
            const Vector3d d = box.minimum_image(ri - rj);
            CHECK(d.x() == Approx(-0.3 * sx).margin(1e-12));
            CHECK(d.y() == Approx(-0.3 * sy).margin(1e-12));
            CHECK(d.z() == Approx(-0.4).margin(1e-12));  // z is not periodic
        }
    // Exactly half a box stays within [-L/2, L/2]; z never wraps.
    CHECK(std::abs(box.minimum_image(Vector3d(5.0, -5.0, 0.0)).x()) == 5.0);
    CHECK(box.minimum_image(Vector3d(0.0, 0.0, 8.0)).z() == 8.0);
}

TEST_CASE("wrapping maps into the interval from 0 to L", "[box]") {
    const PeriodicBox box{10.0};
    CHECK(box.wrap(-0.25) == Approx(9.75));
    CHECK(box.wrap(10.25) == Approx(0.25));
    CHECK(box.wrap(-1e-18) < 10.0);
    CHECK(box.wrap(-1e-18) >= 0.0);
    const Vector3d r = box.wrap(Vector3d(-1.0, 23.0, -7.0));
    CHECK(r.x() == Approx(9.0));
    CHECK(r.y() == Approx(3.0));
    CHECK(r.z() == -7.0);
    for (double c : {-3.25, -1e-18, 0.0, 4.5, 9.999, 10.0, 12.5}) CHECK(box.wrap_near(c) == box.wrap(c));
}
