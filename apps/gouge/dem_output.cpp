// SPDX-License-Identifier: MIT
// `gouge dem run`'s progress line on stderr (see dem_output.hpp).
#include "dem_output.hpp"

#include <iostream>

#include "commands.hpp"

namespace gouge::cli {

Progress::Progress() : io::RunProgress(progress_on_terminal(), std::cerr) {}

}  // namespace gouge::cli
