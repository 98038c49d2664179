// SPDX-License-Identifier: MIT
// The failure kinds of the command line and their exit codes, and the one mapper of the libraries' exceptions.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include <gouge/io/errors.hpp>

namespace gouge::cli {

inline constexpr int exit_bad_input = 2;  // a scene, a flag or a value the user can fix
inline constexpr int exit_failure = 3;    // the solver or the physics failed: where and why

// Bad input: gouge::io's, whose message names the key, the value and what is allowed (and carries them as data).
using InputError = io::InputError;
using io::from_invalid;
using io::out_of_range;

// A solver or physics failure: the message says where (time, step) and why.
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs f with every exception mapped to the command line's two kinds. InputError, RunFailure and io::OutputError
// pass through; slider's and dem's InvalidParameter -> InputError (from their fields, never their text; dem's field
// named as its scene key); slider::SolverFailure and dem::PhysicsFailure -> RunFailure; any other exception ->
// RunFailure "CONTEXT: what" (unchanged with an empty context). With writing_into (the output directory of a
// writing step), the other exceptions read "writing into 'DIR' failed: " and the reason.
void with_errors(const std::string& context, const std::function<void()>& f,
                 const std::filesystem::path* writing_into = nullptr);

// The writing step of a command: with_errors naming the output directory.
inline void with_output_errors(const std::filesystem::path& dir, const std::function<void()>& f) {
  with_errors("", f, &dir);
}

}  // namespace gouge::cli
