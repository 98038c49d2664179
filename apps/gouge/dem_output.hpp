// SPDX-License-Identifier: MIT
// `gouge dem run`'s writers: the appended files and the progress line (gouge::io's), the line on stderr.
#pragma once

#include <gouge/io/appended_output.hpp>
#include <gouge/io/run_progress.hpp>

namespace gouge::cli {

using io::open_appended;
using io::sync_file;

// The progress line on stderr, only when stderr is a terminal and CI is unset (progress_on_terminal).
struct Progress : io::RunProgress {
  Progress();
};

}  // namespace gouge::cli
