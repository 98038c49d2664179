// SPDX-License-Identifier: MIT
// The one conversion of a duration to a number of time steps.
#pragma once

#include <cmath>
#include <cstdint>

#include "gouge/dem/errors.hpp"

namespace gouge::dem {

/// The number of steps of size dt that a duration `time` takes: time / dt rounded to the nearest integer
/// (halves away from zero, std::llround). Rounding, not ceil or floor, so that a duration that is a whole
/// number of steps up to floating-point error (0.3 / 0.1 = 2.9999999999999996) gives that number; a run
/// covers the requested duration to within half a step. Needs dt > 0 (finite) and time >= 0 (finite);
/// throws InvalidParameter (fields "dt", "time") otherwise, or if time / dt exceeds 2^62 steps.
[[nodiscard]] inline std::int64_t steps_for(double time, double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw InvalidParameter("dt", dt, "dt > 0 (finite)", "steps_for");
    if (!(time >= 0.0) || !std::isfinite(time)) throw InvalidParameter("time", time, "time >= 0 (finite)", "steps_for");
    const double n = time / dt;
    if (!(n < 4.611686018427388e18)) throw InvalidParameter("time", time, "time / dt < 2^62 steps", "steps_for");
    return static_cast<std::int64_t>(std::llround(n));
}

}  // namespace gouge::dem
