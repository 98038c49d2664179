// SPDX-License-Identifier: MIT
// The two failure kinds of the command line, their exit codes, and the one format of a bad value.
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

// "key 'KEY' = VALUE is not allowed: allowed ALLOWED": every value a library's validate() refuses is shown
// from the error's fields (field, value, allowed), never from its message text.
inline InputError out_of_range(const std::string& key, const std::string& value, const std::string& allowed) {
  return InputError("key '" + key + "' = " + value + " is not allowed: allowed " + allowed);
}

// The same for any typed parameter error of the libraries (gouge::slider, gouge::dem), which all carry the
// field, the value as text and the allowed range; key_of maps the library's field name to the scene key.
template <class E, class KeyOf>
InputError from_invalid(const E& e, KeyOf&& key_of) {
  return out_of_range(key_of(e.field()), e.value(), e.allowed());
}
template <class E>
InputError from_invalid(const E& e) {
  return out_of_range(e.field(), e.value(), e.allowed());
}

}  // namespace gouge::cli
