// SPDX-License-Identifier: MIT
// The two failure kinds of the command line and their exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace gouge::cli {

inline constexpr int exit_bad_input = 2;  // a scene, a flag or a value the user can fix
inline constexpr int exit_failure = 3;    // the solver or the physics failed: where and why

// Bad input: the message names the key, the value and what is allowed.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A solver or physics failure: the message says where (time, step) and why.
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gouge::cli
