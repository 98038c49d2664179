// SPDX-License-Identifier: MIT
// Typed errors of gouge::dem: bad scene parameters and numerical/physical failures during a run.
#pragma once

#include <stdexcept>
#include <string>

namespace gouge::dem {

/// A scene parameter is outside its allowed range. The message names the field, the value and the range.
class InvalidParameter : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// The simulation blew up (NaN, or an overlap beyond Scene::max_overlap·d). The message names the step
/// and the likely cause (time step too large for k/m, pressure or velocity too high). A CLI maps it to exit 3.
class PhysicsFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A checkpoint stream is refused: truncated, the wrong magic number, an unsupported version, or a count, index or
/// value that does not fit the rest (the message says which).
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace gouge::dem
